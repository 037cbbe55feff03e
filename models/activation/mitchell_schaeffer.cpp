// The Mitchell–Schaeffer two-current model (C. C. Mitchell, D. G. Schaeffer, A two-current model
// for the dynamics of cardiac membrane, Bull Math Biol 65:767–793 (2003),
// doi:10.1016/S0092-8240(03)00041-7), in the dimensionless potential v and t in ms:
//   dv/dt = J_in + J_out + J_stim,   J_in = h v^2 (1 - v) / tau_in,   J_out = -v / tau_out,
//   dh/dt = (1 - h) / tau_open   if v < v_gate,
//           -h / tau_close       if v >= v_gate,
// tau_in = 0.3 ms, tau_out = 6 ms, tau_open = 120 ms, tau_close = 150 ms, v_gate = 0.13 (the
// paper's values). The paper's v is dimensionless; here it is scaled to mV as
// V_m = V_min + (V_max - V_min) v with V_min = -80 mV, V_max = +20 mV by default (our choice, the
// same 100 mV span as aliev_panfilov; set V_min = 0, V_max = 1 for the paper's units).
//
// Units: the state is (V_m in mV, h dimensionless); rhs() returns d/dt per second, gates() tau in
// s; J_stim = I_stim/(V_max - V_min) with I_stim in mV/ms (uA/uF), > 0 depolarising.
// h is a gate in the StateInfo sense: dh/dt = (h_inf - h)/tau_h with h_inf = 1, tau_h = tau_open
// below v_gate and h_inf = 0, tau_h = tau_close above it, neither depending on h.
#include "models/activation/ionic_model.hpp"
#include "models/activation/register.hpp"

namespace poroheart {
namespace {

class MitchellSchaeffer : public IonicModel {
 public:
  explicit MitchellSchaeffer(const Params& p)
      : tau_in_(p["tau_in"]), tau_out_(p["tau_out"]), tau_open_(p["tau_open"]), tau_close_(p["tau_close"]),
        v_gate_(p["v_gate"]), V_min_(p["V_min"]), V_max_(p["V_max"]) {
    if (!(V_max_ > V_min_)) throw InputError("mitchell_schaeffer: V_max must exceed V_min");
    dV_ = V_max_ - V_min_;
  }

  std::vector<StateInfo> states() const override { return {{"V_m", "mV", V_min_, false}, {"h", "1", 1.0, true}}; }

  void rhs(double, std::span<const double> y, const ActivationInputs& in, std::span<double> dydt) const override {
    const double v = (y[0] - V_min_) / dV_, h = y[1];
    const double J_in = h * v * v * (1.0 - v) / tau_in_, J_out = -v / tau_out_;
    dydt[0] = per_s * (dV_ * (J_in + J_out) + in.I_stim);
    dydt[1] = per_s * (v < v_gate_ ? (1.0 - h) / tau_open_ : -h / tau_close_);
  }

  bool jacobian(double, std::span<const double> y, const ActivationInputs&, std::span<double> J) const override {
    const double v = (y[0] - V_min_) / dV_, h = y[1];
    J[0] = per_s * (h * (2.0 * v - 3.0 * v * v) / tau_in_ - 1.0 / tau_out_);  // dV_ cancels
    J[1] = per_s * dV_ * v * v * (1.0 - v) / tau_in_;
    J[2] = 0.0;  // dh/dt is piecewise constant in V_m
    J[3] = per_s * (v < v_gate_ ? -1.0 / tau_open_ : -1.0 / tau_close_);
    return true;
  }

  bool gates(double, std::span<const double> y, const ActivationInputs&, std::span<double> y_inf,
             std::span<double> tau) const override {
    const bool open = (y[0] - V_min_) / dV_ < v_gate_;
    y_inf[1] = open ? 1.0 : 0.0;
    tau[1] = (open ? tau_open_ : tau_close_) / per_s;
    return true;
  }

 private:
  static constexpr double per_s = 1000.0;  // d/dt per ms -> per s
  double tau_in_, tau_out_, tau_open_, tau_close_, v_gate_, V_min_, V_max_, dV_ = 0.0;
};

}  // namespace

void register_mitchell_schaeffer(Registry<ActivationModel>& r) {
  r.add<MitchellSchaeffer>(
      "mitchell_schaeffer", "Mitchell-Schaeffer 2003 two-current model, V_m = -80 + 100 v mV (ms inside)",
      {{"tau_in", "ms", 0.3, Range::positive(), "time constant of the inward current"},
       {"tau_out", "ms", 6.0, Range::positive(), "time constant of the outward current"},
       {"tau_open", "ms", 120.0, Range::positive(), "recovery of the gate h below v_gate"},
       {"tau_close", "ms", 150.0, Range::positive(), "closing of the gate h above v_gate"},
       {"v_gate", "1", 0.13, {0.0, 1.0, true, true}, "dimensionless potential at which h switches"},
       {"V_min", "mV", -80.0, {}, "potential of v = 0 (rest)"},
       {"V_max", "mV", 20.0, {}, "potential of v = 1, > V_min"}});
}

}  // namespace poroheart
