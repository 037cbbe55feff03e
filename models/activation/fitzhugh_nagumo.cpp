// The FitzHugh–Nagumo excitable membrane (R. FitzHugh, Impulses and physiological states in
// theoretical models of nerve membrane, Biophys J 1:445–466 (1961), doi:10.1016/S0006-3495(61)86902-6;
// J. Nagumo, S. Arimoto, S. Yoshizawa, An active pulse transmission line simulating nerve axon,
// Proc IRE 50:2061–2070 (1962), doi:10.1109/JRPROC.1962.288235) in the cardiac scaling of Sundnes,
// Lines, Cai, Nielsen, Mardal, Tveito, Computing the Electrical Activity in the Heart (Springer
// 2006, doi:10.1007/3-540-33437-8), section 2.4.1 (also cbcbeat's FitzHughNagumoManual), with the
// potential v in mV, the recovery variable s in mV and t in ms:
//   dv/dt = c1/v_amp^2 (v - v_rest)(v - v_th)(v_peak - v) - c2/v_amp (v - v_rest) s + I_stim,
//   ds/dt = b (v - v_rest - c3 s),
//   v_amp = v_peak - v_rest,  v_th = v_rest + a v_amp,
// a = 0.13, b = 0.013 1/ms, c1 = 0.26 1/ms, c2 = 0.1 1/ms, c3 = 1, v_rest = -85 mV, v_peak = 40 mV.
// The cubic is the fast excitation (rest v_rest, threshold v_th, excited branch near v_peak); s
// is the classic linear FitzHugh recovery.
//
// Units: native ms and mV inside; rhs() returns d/dt per second (x 1000), gates() tau in s.
// I_stim is in mV/ms (uA/uF), > 0 depolarises. s is a gate in the StateInfo sense:
// ds/dt = (s_inf - s)/tau_s with s_inf = (v - v_rest)/c3 and tau_s = 1/(b c3), neither depending on s.
#include "models/activation/ionic_model.hpp"
#include "models/activation/register.hpp"

namespace poroheart {
namespace {

class FitzHughNagumo : public IonicModel {
 public:
  explicit FitzHughNagumo(const Params& p)
      : a_(p["a"]), b_(p["b"]), c1_(p["c1"]), c2_(p["c2"]), c3_(p["c3"]), v_rest_(p["v_rest"]), v_peak_(p["v_peak"]) {
    if (!(v_peak_ > v_rest_)) throw InputError("fitzhugh_nagumo: v_peak must exceed v_rest");
    v_amp_ = v_peak_ - v_rest_;
    v_th_ = v_rest_ + a_ * v_amp_;
  }

  std::vector<StateInfo> states() const override {
    return {{"v", "mV", v_rest_, false}, {"s", "mV", 0.0, true}};
  }

  void rhs(double, std::span<const double> y, const ActivationInputs& in, std::span<double> dydt) const override {
    const double v = y[0], s = y[1];
    const double I =
        c1_ / (v_amp_ * v_amp_) * (v - v_rest_) * (v - v_th_) * (v_peak_ - v) - c2_ / v_amp_ * (v - v_rest_) * s;
    dydt[0] = per_s * (I + in.I_stim);
    dydt[1] = per_s * b_ * (v - v_rest_ - c3_ * s);
  }

  bool jacobian(double, std::span<const double> y, const ActivationInputs&, std::span<double> J) const override {
    const double v = y[0], s = y[1];
    const double A = v - v_rest_, B = v - v_th_, C = v_peak_ - v;
    const double k = c1_ / (v_amp_ * v_amp_);
    J[0] = per_s * (k * (B * C + A * C - A * B) - c2_ / v_amp_ * s);  // d(dv/dt)/dv
    J[1] = per_s * (-c2_ / v_amp_ * A);                                 // d(dv/dt)/ds
    J[2] = per_s * b_;
    J[3] = per_s * (-b_ * c3_);
    return true;
  }

  bool gates(double, std::span<const double> y, const ActivationInputs&, std::span<double> y_inf,
             std::span<double> tau) const override {
    y_inf[1] = (y[0] - v_rest_) / c3_;
    tau[1] = 1.0 / (per_s * b_ * c3_);
    return true;
  }

 private:
  static constexpr double per_s = 1000.0;  // d/dt per ms -> per s
  double a_, b_, c1_, c2_, c3_, v_rest_, v_peak_, v_amp_ = 0.0, v_th_ = 0.0;
};

}  // namespace

void register_fitzhugh_nagumo(Registry<ActivationModel>& r) {
  r.add<FitzHughNagumo>(
      "fitzhugh_nagumo",
      "FitzHugh-Nagumo membrane in the cardiac scaling of Sundnes et al. 2006 (v, s in mV; ms inside)",
      {{"a", "1", 0.13, Range::closed(0.0, 1.0), "threshold as a fraction of v_peak - v_rest"},
       {"b", "1/ms", 0.013, Range::positive(), "rate of the recovery variable"},
       {"c1", "1/ms", 0.26, Range::positive(), "strength of the cubic excitation"},
       {"c2", "1/ms", 0.1, Range::non_negative(), "coupling of the recovery variable into dv/dt"},
       {"c3", "1", 1.0, Range::positive(), "decay of the recovery variable"},
       {"v_rest", "mV", -85.0, {}, "resting potential"},
       {"v_peak", "mV", 40.0, {}, "peak potential (upper root of the cubic), > v_rest"}});
}

}  // namespace poroheart
