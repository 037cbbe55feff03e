// The seed's activation law for the porous heart (equations 4.194–4.196 of the seed; 4C's "active
// stress evolution" summand, Wall et al.): an activation signal
//   u(t) = u_min + (u_max - u_min) f(t),
//   f(t) = (0.5 tanh(t / t_up) + 0.5) tanh(t / t_rise) exp(-(t / t_decay)^20),
// with t_up = 1e-5 s, t_rise = 0.1 s, t_decay = 0.54 s, drives the active stress
//   d sigma_a / dt = -|u(t)| sigma_a + sigma_0 |u(t)|_+,   |u|_+ = max(u, 0),
// u_max = 5 1/s, u_min = -30 1/s, sigma_0 = 400 kPa. The tension is sigma_a; the ODE is linear
// in sigma_a, so its Jacobian is -|u(t)|. The key `signal` replaces the curve by a table u(t) or
// an expression u(t, X) in time and the reference position (models/activation/activation_signal.hpp).
// With a period T > 0 the curve repeats every T (f(t mod T)): one contraction per heartbeat.
#include <cmath>
#include <memory>

#include "models/activation/activation_signal.hpp"
#include "models/activation/register.hpp"

namespace poroheart {
namespace {

class SeedActiveStress : public ActivationModel {
 public:
  SeedActiveStress(const Params& p, const ConfigNode* block)
      : sigma0_(p["sigma0"]), u_max_(p["u_max"]), u_min_(p["u_min"]), t_up_(p["t_up"]), t_rise_(p["t_rise"]),
        t_decay_(p["t_decay"]), period_(p["period"]) {
    if (period_ > 0.0 && period_ < 1.2 * t_decay_)
      throw InputError("seed_active_stress: period " + std::to_string(period_) + " s is shorter than the active phase "
                       "(1.2 t_decay = " + std::to_string(1.2 * t_decay_) + " s): the next beat would start in systole");
    if (!block) return;
    if (auto s = block->optional_child("signal")) signal_ = read_activation_signal(*s);
  }

  std::vector<StateInfo> states() const override { return {{"sigma_a", "kPa", 0.0}}; }

  void rhs(double t, std::span<const double> y, const ActivationInputs& in, std::span<double> dydt) const override {
    const double u = signal(t, in.X);
    dydt[0] = -std::abs(u) * y[0] + sigma0_ * std::max(u, 0.0);
  }
  bool jacobian(double t, std::span<const double>, const ActivationInputs& in, std::span<double> J) const override {
    J[0] = -std::abs(signal(t, in.X));
    return true;
  }
  double tension(double, std::span<const double> y) const override { return y[0]; }
  bool varies_in_space() const override { return signal_ && signal_->varies_in_space(); }

  // u(t, X) (1/s): the given signal, else the seed's curve, eq. 4.195-4.196.
  double signal(double t, const Eigen::Vector3d& X) const {
    if (signal_) return signal_->value(t, X);
    if (period_ > 0.0 && t > 0.0) t = std::fmod(t, period_);  // one curve per heartbeat
    const double f = (0.5 * std::tanh(t / t_up_) + 0.5) * std::tanh(t / t_rise_) * std::exp(-std::pow(t / t_decay_, 20));
    return u_min_ + (u_max_ - u_min_) * f;
  }

 private:
  double sigma0_, u_max_, u_min_, t_up_, t_rise_, t_decay_, period_;
  std::unique_ptr<const ActivationSignal> signal_;  // null: the seed's curve
};

}  // namespace

void register_seed_active_stress(Registry<ActivationModel>& r) {
  r.add<SeedActiveStress>(
      "seed_active_stress",
      "d sigma/dt = -|u| sigma + sigma0 |u|+, u(t) the seed's activation curve (4C) or a given signal u(t, X)",
      {{"sigma0", "kPa", 400.0, Range::positive(), "maximal active stress"},
       {"u_max", "1/s", 5.0, Range::positive(), "activation rate during contraction"},
       {"u_min", "1/s", -30.0, {-1e300, 0.0, false, true}, "deactivation rate (negative)"},
       {"t_up", "s", 1.0e-5, Range::positive(), "onset time scale"},
       {"t_rise", "s", 0.1, Range::positive(), "rise time scale"},
       {"t_decay", "s", 0.54, Range::positive(), "end of the active phase"},
       {"period", "s", 0.0, Range::non_negative(), "heartbeat period: the curve repeats (0: one beat)"}},
      {{"signal", "optional: u instead of the curve (u_max, u_min, t_* unused): {table: FILE.csv} with a header and "
                  "columns t (s), u (1/s), linear between rows; or {expression: \"...\"}, muParser in t (s) and "
                  "the reference position x, y, z (mm), e.g. \"-30 + 35*(t > 0.01*x/10)\""}});
}

}  // namespace poroheart
