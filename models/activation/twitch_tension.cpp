// A prescribed twitch of active tension (no cell ODE: the "prescribed activation" of a scene),
// the alpha-function shape used for active-stress test cases (e.g. Hunter et al. 1998's twitch
// approximations):
//   Ta(t) = T_peak (s / t_peak) exp(1 - s / t_peak),  s = t - t_onset > 0  (0 before the onset),
// which rises to T_peak at s = t_peak and decays afterwards; with a period T > 0 it repeats every
// T (s = (t - t_onset) mod T: one twitch per heartbeat).
#include <cmath>

#include "models/activation/register.hpp"

namespace poroheart {
namespace {

class TwitchTension : public ActivationModel {
 public:
  explicit TwitchTension(const Params& p)
      : T_peak_(p["T_peak"]), t_peak_(p["t_peak"]), t_onset_(p["t_onset"]), period_(p["period"]) {}

  std::vector<StateInfo> states() const override { return {}; }
  void rhs(double, std::span<const double>, const ActivationInputs&, std::span<double>) const override {}
  double tension(double t, std::span<const double>) const override {
    const double s = period_ > 0.0 && t > t_onset_ ? std::fmod(t - t_onset_, period_) : t - t_onset_;
    return s > 0.0 ? T_peak_ * (s / t_peak_) * std::exp(1.0 - s / t_peak_) : 0.0;
  }

 private:
  double T_peak_, t_peak_, t_onset_, period_;
};

}  // namespace

void register_twitch_tension(Registry<ActivationModel>& r) {
  r.add<TwitchTension>("twitch_tension", "prescribed Ta(t) = T_peak (s/t_peak) exp(1 - s/t_peak), no cell ODE",
                       {{"T_peak", "kPa", 100.0, Range::positive(), "peak tension"},
                        {"t_peak", "s", 0.2, Range::positive(), "time from onset to the peak"},
                        {"t_onset", "s", 0.0, Range::non_negative(), "onset"},
                        {"period", "s", 0.0, Range::non_negative(), "heartbeat period (0: one twitch)"}});
}

}  // namespace poroheart
