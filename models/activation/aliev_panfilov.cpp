// The Aliev–Panfilov two-variable model of cardiac excitation (R. R. Aliev, A. V. Panfilov, A simple
// two-variable model of cardiac excitation, Chaos Solitons Fractals 7:293–301 (1996),
// doi:10.1016/0960-0779(95)00089-5), in its dimensionless variables u (potential) and v (recovery):
//   du/dtau = -k u (u - a)(u - 1) - u v + I,
//   dv/dtau = eps(u, v) (-v - k u (u - a - 1)),   eps(u, v) = eps0 + mu1 v / (u + mu2),
// k = 8, a = 0.15, eps0 = 0.002, mu1 = 0.2, mu2 = 0.3 (the paper's values).
// Dimensional scaling as in Nash & Panfilov 2004 (Prog Biophys Mol Biol 85:501,
// doi:10.1016/j.pbiomolbio.2004.01.016) and Göktepe & Kuhl 2009 (Int J Numer Meth Eng 79:156,
// doi:10.1002/nme.2571): V_m = V_rest + (V_peak - V_rest) u with V_rest = -80 mV, V_peak = +20 mV
// (100 mV per unit of u), and t = t_scale tau with t_scale = 12.9 ms per dimensionless time unit.
//
// Units: the state is (V_m in mV, v dimensionless); rhs() returns d/dt per second:
//   dV_m/dt = (V_peak - V_rest)/t_scale du/dtau + I_stim,   dv/dt = (1/t_scale) dv/dtau,
// with I_stim in mV/ms (uA/uF), > 0 depolarising (i.e. I = t_scale I_stim/(V_peak - V_rest)).
// v is not a gate: eps depends on v. The model is singular at u = -mu2 (V_m = -110 mV by default),
// far below its physiological range.
#include "models/activation/ionic_model.hpp"
#include "models/activation/register.hpp"

namespace poroheart {
namespace {

class AlievPanfilov : public IonicModel {
 public:
  explicit AlievPanfilov(const Params& p)
      : k_(p["k"]), a_(p["a"]), eps0_(p["eps0"]), mu1_(p["mu1"]), mu2_(p["mu2"]), V_rest_(p["V_rest"]),
        V_peak_(p["V_peak"]), t_scale_(p["t_scale"]) {
    if (!(V_peak_ > V_rest_)) throw InputError("aliev_panfilov: V_peak must exceed V_rest");
    dV_ = V_peak_ - V_rest_;
    rate_ = 1000.0 / t_scale_;  // dimensionless time units per second
  }

  std::vector<StateInfo> states() const override { return {{"V_m", "mV", V_rest_, false}, {"v", "1", 0.0, false}}; }

  void rhs(double, std::span<const double> y, const ActivationInputs& in, std::span<double> dydt) const override {
    const double u = (y[0] - V_rest_) / dV_, v = y[1];
    const double du = -k_ * u * (u - a_) * (u - 1.0) - u * v;
    const double eps = eps0_ + mu1_ * v / (u + mu2_);
    const double dv = eps * (-v - k_ * u * (u - a_ - 1.0));
    dydt[0] = rate_ * dV_ * du + 1000.0 * in.I_stim;
    dydt[1] = rate_ * dv;
  }

  bool jacobian(double, std::span<const double> y, const ActivationInputs&, std::span<double> J) const override {
    const double u = (y[0] - V_rest_) / dV_, v = y[1];
    const double du_du = -k_ * (3.0 * u * u - 2.0 * (1.0 + a_) * u + a_) - v, du_dv = -u;
    const double w = u + mu2_;
    const double eps = eps0_ + mu1_ * v / w;
    const double g = -v - k_ * u * (u - a_ - 1.0);
    const double dv_du = -mu1_ * v / (w * w) * g + eps * (-k_ * (2.0 * u - a_ - 1.0));
    const double dv_dv = mu1_ / w * g - eps;
    J[0] = rate_ * du_du;  // the factors dV_ of V_m = V_rest + dV_ u cancel
    J[1] = rate_ * dV_ * du_dv;
    J[2] = rate_ * dv_du / dV_;
    J[3] = rate_ * dv_dv;
    return true;
  }

 private:
  double k_, a_, eps0_, mu1_, mu2_, V_rest_, V_peak_, t_scale_, dV_ = 0.0, rate_ = 0.0;
};

}  // namespace

void register_aliev_panfilov(Registry<ActivationModel>& r) {
  r.add<AlievPanfilov>(
      "aliev_panfilov",
      "Aliev-Panfilov 1996 two-variable model, V_m = -80 + 100 u mV, 12.9 ms per time unit (Nash & Panfilov 2004)",
      {{"k", "1", 8.0, Range::positive(), "strength of the cubic excitation"},
       {"a", "1", 0.15, {0.0, 1.0, true, true}, "excitation threshold (dimensionless potential)"},
       {"eps0", "1", 0.002, Range::positive(), "base rate of the recovery variable"},
       {"mu1", "1", 0.2, Range::non_negative(), "recovery rate parameter mu1"},
       {"mu2", "1", 0.3, Range::positive(), "recovery rate parameter mu2"},
       {"V_rest", "mV", -80.0, {}, "potential of u = 0"},
       {"V_peak", "mV", 20.0, {}, "potential of u = 1, > V_rest"},
       {"t_scale", "ms", 12.9, Range::positive(), "duration of one dimensionless time unit"}});
}

}  // namespace poroheart
