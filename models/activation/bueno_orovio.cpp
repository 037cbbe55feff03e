// The minimal ventricular model (A. Bueno-Orovio, E. M. Cherry, F. H. Fenton, Minimal model for
// human ventricular action potentials in tissue, J Theor Biol 253:544–560 (2008),
// doi:10.1016/j.jtbi.2008.03.029), in the dimensionless potential u and t in ms:
//   du/dt = -(J_fi + J_so + J_si) + J_stim
//   dv/dt = (1 - H(u - theta_v)) (v_inf - v)/tau_v^- - H(u - theta_v) v/tau_v^+
//   dw/dt = (1 - H(u - theta_w)) (w_inf - w)/tau_w^- - H(u - theta_w) w/tau_w^+
//   ds/dt = ((1 + tanh(k_s (u - u_s)))/2 - s)/tau_s
//   J_fi = -v H(u - theta_v) (u - theta_v)(u_u - u)/tau_fi
//   J_so = (u - u_o)(1 - H(u - theta_w))/tau_o + H(u - theta_w)/tau_so
//   J_si = -H(u - theta_w) w s/tau_si
//   tau_v^- = (1 - H(u - theta_v^-)) tau_v1^- + H(u - theta_v^-) tau_v2^-
//   tau_w^- = tau_w1^- + (tau_w2^- - tau_w1^-)(1 + tanh(k_w^- (u - u_w^-)))/2
//   tau_so  = tau_so1 + (tau_so2 - tau_so1)(1 + tanh(k_so (u - u_so)))/2
//   tau_s   = (1 - H(u - theta_w)) tau_s1 + H(u - theta_w) tau_s2
//   tau_o   = (1 - H(u - theta_o)) tau_o1 + H(u - theta_o) tau_o2
//   v_inf   = 1 if u < theta_v^-, 0 otherwise
//   w_inf   = (1 - H(u - theta_o))(1 - u/tau_w_inf) + H(u - theta_o) w_inf^*
// with H the Heaviside step (H(0) = 0 here). Default parameters: the paper's EPI set (its parameter
// table; cross-checked with a public implementation's EPI set): u_o = 0, u_u = 1.55, theta_v = 0.3,
// theta_w = 0.13, theta_v^- = 0.006, theta_o = 0.006, tau_v1^- = 60, tau_v2^- = 1150,
// tau_v^+ = 1.4506, tau_w1^- = 60, tau_w2^- = 15, k_w^- = 65, u_w^- = 0.03, tau_w^+ = 200,
// tau_fi = 0.11, tau_o1 = 400, tau_o2 = 6, tau_so1 = 30.0181, tau_so2 = 0.9957, k_so = 2.0458,
// u_so = 0.65, tau_s1 = 2.7342, tau_s2 = 16, k_s = 2.0994, u_s = 0.9087, tau_si = 1.8875,
// tau_w_inf = 0.07, w_inf^* = 0.94 (times in ms). Initial state u = 0, v = 1, w = 1, s = 0.
//
// Units: the state is (V_m in mV, v, w, s dimensionless) with the paper's rescaling
// V_m = 85.7 u - 84 mV; rhs() returns d/dt per second, gates() tau in s; J_stim = I_stim/85.7 with
// I_stim in mV/ms (uA/uF), > 0 depolarising. v, w and s are gates in the StateInfo sense: below
// theta_v (theta_w) v (w) relaxes to v_inf (w_inf) with tau_v^- (tau_w^-), above it to 0 with
// tau_v^+ (tau_w^+); s to (1 + tanh(k_s (u - u_s)))/2 with tau_s; all of them functions of u alone.
#include <cmath>

#include "models/activation/ionic_model.hpp"
#include "models/activation/register.hpp"

namespace poroheart {
namespace {

class BuenoOrovio : public IonicModel {
 public:
  explicit BuenoOrovio(const Params& p)
      : u_o_(p["u_o"]), u_u_(p["u_u"]), theta_v_(p["theta_v"]), theta_w_(p["theta_w"]), theta_vm_(p["theta_v_minus"]),
        theta_o_(p["theta_o"]), tau_v1m_(p["tau_v1_minus"]), tau_v2m_(p["tau_v2_minus"]), tau_vp_(p["tau_v_plus"]),
        tau_w1m_(p["tau_w1_minus"]), tau_w2m_(p["tau_w2_minus"]), k_wm_(p["k_w_minus"]), u_wm_(p["u_w_minus"]),
        tau_wp_(p["tau_w_plus"]), tau_fi_(p["tau_fi"]), tau_o1_(p["tau_o1"]), tau_o2_(p["tau_o2"]),
        tau_so1_(p["tau_so1"]), tau_so2_(p["tau_so2"]), k_so_(p["k_so"]), u_so_(p["u_so"]), tau_s1_(p["tau_s1"]),
        tau_s2_(p["tau_s2"]), k_s_(p["k_s"]), u_s_(p["u_s"]), tau_si_(p["tau_si"]), tau_winf_(p["tau_w_inf"]),
        w_infstar_(p["w_inf_star"]), V_scale_(p["V_scale"]), V_offset_(p["V_offset"]) {}

  std::vector<StateInfo> states() const override {
    return {{"V_m", "mV", V_offset_, false}, {"v", "1", 1.0, true}, {"w", "1", 1.0, true}, {"s", "1", 0.0, true}};
  }

  void rhs(double, std::span<const double> y, const ActivationInputs& in, std::span<double> dydt) const override {
    const double u = (y[0] - V_offset_) / V_scale_, v = y[1], w = y[2], s = y[3];
    const Kinetics k = kinetics(u);
    const double J_fi = above(u, theta_v_) ? -v * (u - theta_v_) * (u_u_ - u) / tau_fi_ : 0.0;
    const double J_so = above(u, theta_w_) ? 1.0 / k.tau_so : (u - u_o_) / k.tau_o;
    const double J_si = above(u, theta_w_) ? -w * s / tau_si_ : 0.0;
    dydt[0] = per_s * (V_scale_ * -(J_fi + J_so + J_si) + in.I_stim);
    dydt[1] = per_s * (k.v_inf - v) / k.tau_v;
    dydt[2] = per_s * (k.w_inf - w) / k.tau_w;
    dydt[3] = per_s * (k.s_inf - s) / k.tau_s;
  }

  bool jacobian(double, std::span<const double> y, const ActivationInputs&, std::span<double> J) const override {
    const double u = (y[0] - V_offset_) / V_scale_, v = y[1], w = y[2], s = y[3];
    const Kinetics k = kinetics(u);
    // Derivatives with respect to u and the gates, per ms; row r, column c at J[4 r + c].
    double dfu_du = 0.0, dfu_dv = 0.0, dfu_dw = 0.0, dfu_ds = 0.0;
    if (above(u, theta_v_)) {
      dfu_du += v * (u_u_ + theta_v_ - 2.0 * u) / tau_fi_;  // -dJ_fi/du
      dfu_dv += (u - theta_v_) * (u_u_ - u) / tau_fi_;      // -dJ_fi/dv
    }
    if (above(u, theta_w_)) {
      dfu_du += k.dtau_so / (k.tau_so * k.tau_so);  // -d(1/tau_so)/du
      dfu_dw = s / tau_si_;
      dfu_ds = w / tau_si_;
    } else {
      dfu_du -= 1.0 / k.tau_o;
    }
    const double dfw_du =
        above(u, theta_w_) ? 0.0 : k.dw_inf / k.tau_w - (k.w_inf - w) * k.dtau_w / (k.tau_w * k.tau_w);
    const double dfs_du = k.ds_inf / k.tau_s;
    for (int i = 0; i < 16; ++i) J[i] = 0.0;
    J[0] = per_s * dfu_du;  // the factors V_scale of V_m = V_offset + V_scale u cancel
    J[1] = per_s * V_scale_ * dfu_dv;
    J[2] = per_s * V_scale_ * dfu_dw;
    J[3] = per_s * V_scale_ * dfu_ds;
    J[5] = -per_s / k.tau_v;  // dv/dt is piecewise constant in u
    J[8] = per_s * dfw_du / V_scale_;
    J[10] = -per_s / k.tau_w;
    J[12] = per_s * dfs_du / V_scale_;
    J[15] = -per_s / k.tau_s;
    return true;
  }

  bool gates(double, std::span<const double> y, const ActivationInputs&, std::span<double> y_inf,
             std::span<double> tau) const override {
    const Kinetics k = kinetics((y[0] - V_offset_) / V_scale_);
    y_inf[1] = k.v_inf;
    y_inf[2] = k.w_inf;
    y_inf[3] = k.s_inf;
    tau[1] = k.tau_v / per_s;
    tau[2] = k.tau_w / per_s;
    tau[3] = k.tau_s / per_s;
    return true;
  }

 private:
  static constexpr double per_s = 1000.0;  // d/dt per ms -> per s
  static bool above(double u, double theta) { return u > theta; }  // H(u - theta), H(0) = 0

  // The u-dependent quantities (times in ms): steady states and time constants of the gates as
  // in dy/dt = (y_inf - y)/tau, tau_o, tau_so, and the u-derivatives the Jacobian needs.
  struct Kinetics {
    double v_inf, tau_v, w_inf, tau_w, s_inf, tau_s, tau_o, tau_so;
    double dw_inf, dtau_w, ds_inf, dtau_so;
  };
  Kinetics kinetics(double u) const {
    Kinetics k{};
    const bool Hv = above(u, theta_v_), Hw = above(u, theta_w_), Hvm = above(u, theta_vm_), Ho = above(u, theta_o_);
    k.v_inf = Hv ? 0.0 : (Hvm ? 0.0 : 1.0);
    k.tau_v = Hv ? tau_vp_ : (Hvm ? tau_v2m_ : tau_v1m_);
    const double tw = std::tanh(k_wm_ * (u - u_wm_));
    const double tau_wm = tau_w1m_ + (tau_w2m_ - tau_w1m_) * 0.5 * (1.0 + tw);
    const double w_inf_below = Ho ? w_infstar_ : 1.0 - u / tau_winf_;
    k.w_inf = Hw ? 0.0 : w_inf_below;
    k.tau_w = Hw ? tau_wp_ : tau_wm;
    k.dw_inf = Ho ? 0.0 : -1.0 / tau_winf_;
    k.dtau_w = (tau_w2m_ - tau_w1m_) * 0.5 * k_wm_ * (1.0 - tw * tw);
    const double ts = std::tanh(k_s_ * (u - u_s_));
    k.s_inf = 0.5 * (1.0 + ts);
    k.ds_inf = 0.5 * k_s_ * (1.0 - ts * ts);
    k.tau_s = Hw ? tau_s2_ : tau_s1_;
    k.tau_o = Ho ? tau_o2_ : tau_o1_;
    const double tso = std::tanh(k_so_ * (u - u_so_));
    k.tau_so = tau_so1_ + (tau_so2_ - tau_so1_) * 0.5 * (1.0 + tso);
    k.dtau_so = (tau_so2_ - tau_so1_) * 0.5 * k_so_ * (1.0 - tso * tso);
    return k;
  }

  double u_o_, u_u_, theta_v_, theta_w_, theta_vm_, theta_o_, tau_v1m_, tau_v2m_, tau_vp_, tau_w1m_, tau_w2m_, k_wm_,
      u_wm_, tau_wp_, tau_fi_, tau_o1_, tau_o2_, tau_so1_, tau_so2_, k_so_, u_so_, tau_s1_, tau_s2_, k_s_, u_s_,
      tau_si_, tau_winf_, w_infstar_, V_scale_, V_offset_;
};

}  // namespace

void register_bueno_orovio(Registry<ActivationModel>& r) {
  const Range pos = Range::positive(), any{};
  r.add<BuenoOrovio>(
      "bueno_orovio",
      "Bueno-Orovio, Cherry & Fenton 2008 minimal ventricular model, EPI parameters, V_m = 85.7 u - 84 mV",
      {{"u_o", "1", 0.0, any, "resting value of u in J_so"},
       {"u_u", "1", 1.55, pos, "upper value of u in J_fi"},
       {"theta_v", "1", 0.3, pos, "threshold of J_fi and of the v gate"},
       {"theta_w", "1", 0.13, pos, "threshold of J_so, J_si and of the w gate"},
       {"theta_v_minus", "1", 0.006, pos, "threshold of v_inf and tau_v^-"},
       {"theta_o", "1", 0.006, pos, "threshold of tau_o and w_inf"},
       {"tau_v1_minus", "ms", 60.0, pos, "tau_v^- below theta_v^-"},
       {"tau_v2_minus", "ms", 1150.0, pos, "tau_v^- above theta_v^-"},
       {"tau_v_plus", "ms", 1.4506, pos, "tau_v^+ (closing of v)"},
       {"tau_w1_minus", "ms", 60.0, pos, "tau_w^- at low u"},
       {"tau_w2_minus", "ms", 15.0, pos, "tau_w^- at high u"},
       {"k_w_minus", "1", 65.0, pos, "steepness of tau_w^-"},
       {"u_w_minus", "1", 0.03, any, "midpoint of tau_w^-"},
       {"tau_w_plus", "ms", 200.0, pos, "tau_w^+ (closing of w)"},
       {"tau_fi", "ms", 0.11, pos, "time constant of J_fi"},
       {"tau_o1", "ms", 400.0, pos, "tau_o below theta_o"},
       {"tau_o2", "ms", 6.0, pos, "tau_o above theta_o"},
       {"tau_so1", "ms", 30.0181, pos, "tau_so at low u"},
       {"tau_so2", "ms", 0.9957, pos, "tau_so at high u"},
       {"k_so", "1", 2.0458, pos, "steepness of tau_so"},
       {"u_so", "1", 0.65, any, "midpoint of tau_so"},
       {"tau_s1", "ms", 2.7342, pos, "tau_s below theta_w"},
       {"tau_s2", "ms", 16.0, pos, "tau_s above theta_w"},
       {"k_s", "1", 2.0994, pos, "steepness of s_inf"},
       {"u_s", "1", 0.9087, any, "midpoint of s_inf"},
       {"tau_si", "ms", 1.8875, pos, "time constant of J_si"},
       {"tau_w_inf", "1", 0.07, pos, "slope parameter of w_inf below theta_o"},
       {"w_inf_star", "1", 0.94, {0.0, 1.0, false, false}, "w_inf above theta_o"},
       {"V_scale", "mV", 85.7, pos, "mV per unit of u"},
       {"V_offset", "mV", -84.0, any, "potential of u = 0"}});
}

}  // namespace poroheart
