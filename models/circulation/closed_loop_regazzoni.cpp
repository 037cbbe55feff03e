// Closed-loop lumped circulation of Regazzoni et al., J Comput Phys 457 (2022) 111083 (its
// circulation model and the parameters of its reference case, converted from mmHg, mL, s to kPa,
// mm^3, s; the same values are the defaults of fenicsx-pulse's `circulation` package): the two
// ventricles are the 3D model's cavities (lv, rv), the atria are time-varying elastances, the
// systemic and pulmonary circulations are each an arterial and a venous R-L-C compartment, and
// the four valves are diodes (SmoothDiode: mitral MV, aortic AV, tricuspid TV, pulmonary PV).
// States: p_lv, p_rv (the cavities' pressures), V_la, V_ra, p_ar_sys, p_ven_sys, p_ar_pul,
// p_ven_pul, Q_ar_sys, Q_ven_sys, Q_ar_pul, Q_ven_pul. In conservation form:
//   d/dt V_lv + Q_AV - Q_MV = 0,           d/dt V_rv + Q_PV - Q_TV = 0,
//   d/dt V_la + Q_MV - Q_ven_pul = 0,      d/dt V_ra + Q_TV - Q_ven_sys = 0,
//   d/dt (C_ar_sys p_ar_sys) + Q_ar_sys - Q_AV = 0,   d/dt (C_ven_sys p_ven_sys) + Q_ven_sys - Q_ar_sys = 0,
//   d/dt (C_ar_pul p_ar_pul) + Q_ar_pul - Q_PV = 0,   d/dt (C_ven_pul p_ven_pul) + Q_ven_pul - Q_ar_pul = 0,
//   d/dt (L_ar_sys Q_ar_sys) + R_ar_sys Q_ar_sys + p_ven_sys - p_ar_sys = 0, and likewise
//   Q_ven_sys (to p_ra), Q_ar_pul (to p_ven_pul), Q_ven_pul (to p_la),
// with p_la = E_la(t) (V_la - V0_la), p_ra = E_ra(t) (V_ra - V0_ra), E(t) = E_B + E_A phi(t) and
// the atrial activation phi(t) = (1 - cos(pi s / T_C)) / 2 for s = (t - t_C) mod T_HB in [0, T_C),
// (1 + cos(pi s / T_R)) / 2 for s = (t - t_C - T_C) mod T_HB in [0, T_R), else 0.
// The blood volume V_lv + V_rv + V_la + V_ra + sum C p is conserved: the flows cancel in the sum.
#include <cmath>
#include <numbers>

#include "models/circulation/register.hpp"

namespace poroheart {
namespace {

constexpr double mmHg = 0.1333224;  // kPa
constexpr double mL = 1000.0;       // mm^3

// The atrial activation of Regazzoni et al. 2022: contraction over T_C from t_C, then
// relaxation over T_R, every heartbeat T_HB.
double atrial_activation(double t, double t_C, double T_C, double T_R, double T_HB) {
  const double s_c = std::fmod(std::fmod(t - t_C, T_HB) + T_HB, T_HB);
  if (s_c < T_C) return 0.5 * (1.0 - std::cos(std::numbers::pi * s_c / T_C));
  const double s_r = s_c - T_C;
  if (s_r < T_R) return 0.5 * (1.0 + std::cos(std::numbers::pi * s_r / T_R));
  return 0.0;
}

class ClosedLoopRegazzoni : public CirculationByAD<ClosedLoopRegazzoni> {
 public:
  explicit ClosedLoopRegazzoni(const Params& p)
      : mv_{p["R_min"], p["R_max"], p["delta"]}, av_(mv_), tv_(mv_), pv_(mv_),
        R_ar_sys_(p["R_ar_sys"]), C_ar_sys_(p["C_ar_sys"]), L_ar_sys_(p["L_ar_sys"]),
        R_ven_sys_(p["R_ven_sys"]), C_ven_sys_(p["C_ven_sys"]), L_ven_sys_(p["L_ven_sys"]),
        R_ar_pul_(p["R_ar_pul"]), C_ar_pul_(p["C_ar_pul"]), L_ar_pul_(p["L_ar_pul"]),
        R_ven_pul_(p["R_ven_pul"]), C_ven_pul_(p["C_ven_pul"]), L_ven_pul_(p["L_ven_pul"]),
        EA_la_(p["EA_la"]), EB_la_(p["EB_la"]), V0_la_(p["V0_la"]),
        EA_ra_(p["EA_ra"]), EB_ra_(p["EB_ra"]), V0_ra_(p["V0_ra"]),
        T_HB_(p["T_HB"]), t_C_(p["t_C_atria"]), T_C_(p["T_C_atria"]), T_R_(p["T_R_atria"]) {
    const char* names[] = {"p_lv0", "p_rv0", "V_la0", "V_ra0", "p_ar_sys0", "p_ven_sys0", "p_ar_pul0", "p_ven_pul0"};
    for (int i = 0; i < 8; ++i) initial_[i] = p[names[i]];
  }
  std::vector<std::string> cavities() const override { return {"lv", "rv"}; }
  std::vector<CirculationState> states() const override {
    return {{"p_lv", "kPa", initial_[0]},      {"p_rv", "kPa", initial_[1]},      {"V_la", "mm^3", initial_[2]},
            {"V_ra", "mm^3", initial_[3]},     {"p_ar_sys", "kPa", initial_[4]},  {"p_ven_sys", "kPa", initial_[5]},
            {"p_ar_pul", "kPa", initial_[6]},  {"p_ven_pul", "kPa", initial_[7]}, {"Q_ar_sys", "mm^3/s", 0.0},
            {"Q_ven_sys", "mm^3/s", 0.0},      {"Q_ar_pul", "mm^3/s", 0.0},      {"Q_ven_pul", "mm^3/s", 0.0}};
  }
  std::vector<int> cavity_pressures() const override { return {0, 1}; }

  template <class T>
  void equations(double t, const T* y, const T* V, T* q, T* f) const {
    const T &p_lv = y[0], &p_rv = y[1], &V_la = y[2], &V_ra = y[3], &p_ar_sys = y[4], &p_ven_sys = y[5],
            &p_ar_pul = y[6], &p_ven_pul = y[7], &Q_ar_sys = y[8], &Q_ven_sys = y[9], &Q_ar_pul = y[10],
            &Q_ven_pul = y[11];
    const double phi = atrial_activation(t, t_C_, T_C_, T_R_, T_HB_);
    const T p_la = (EB_la_ + EA_la_ * phi) * (V_la - V0_la_);
    const T p_ra = (EB_ra_ + EA_ra_ * phi) * (V_ra - V0_ra_);
    const T dp_mv = p_la - p_lv, dp_av = p_lv - p_ar_sys, dp_tv = p_ra - p_rv, dp_pv = p_rv - p_ar_pul;
    const T Q_mv = mv_.flow(dp_mv), Q_av = av_.flow(dp_av), Q_tv = tv_.flow(dp_tv), Q_pv = pv_.flow(dp_pv);
    q[0] = V[0];
    f[0] = Q_av - Q_mv;
    q[1] = V[1];
    f[1] = Q_pv - Q_tv;
    q[2] = V_la;
    f[2] = Q_mv - Q_ven_pul;
    q[3] = V_ra;
    f[3] = Q_tv - Q_ven_sys;
    q[4] = C_ar_sys_ * p_ar_sys;
    f[4] = Q_ar_sys - Q_av;
    q[5] = C_ven_sys_ * p_ven_sys;
    f[5] = Q_ven_sys - Q_ar_sys;
    q[6] = C_ar_pul_ * p_ar_pul;
    f[6] = Q_ar_pul - Q_pv;
    q[7] = C_ven_pul_ * p_ven_pul;
    f[7] = Q_ven_pul - Q_ar_pul;
    q[8] = L_ar_sys_ * Q_ar_sys;
    f[8] = R_ar_sys_ * Q_ar_sys + p_ven_sys - p_ar_sys;
    q[9] = L_ven_sys_ * Q_ven_sys;
    f[9] = R_ven_sys_ * Q_ven_sys + p_ra - p_ven_sys;
    q[10] = L_ar_pul_ * Q_ar_pul;
    f[10] = R_ar_pul_ * Q_ar_pul + p_ven_pul - p_ar_pul;
    q[11] = L_ven_pul_ * Q_ven_pul;
    f[11] = R_ven_pul_ * Q_ven_pul + p_la - p_ven_pul;
  }

  double compartment_volume(double, const Eigen::VectorXd& y) const override {
    return y(2) + y(3) + C_ar_sys_ * y(4) + C_ven_sys_ * y(5) + C_ar_pul_ * y(6) + C_ven_pul_ * y(7);
  }

 private:
  SmoothDiode mv_, av_, tv_, pv_;
  double R_ar_sys_, C_ar_sys_, L_ar_sys_, R_ven_sys_, C_ven_sys_, L_ven_sys_;
  double R_ar_pul_, C_ar_pul_, L_ar_pul_, R_ven_pul_, C_ven_pul_, L_ven_pul_;
  double EA_la_, EB_la_, V0_la_, EA_ra_, EB_ra_, V0_ra_;
  double T_HB_, t_C_, T_C_, T_R_;
  double initial_[8];
};

}  // namespace

void register_closed_loop_regazzoni(Registry<CirculationModel>& r) {
  const double R = mmHg / mL, C = mL / mmHg, E = mmHg / mL;  // resistance, compliance, elastance
  const Range pos = Range::positive();
  r.add<ClosedLoopRegazzoni>(
      "closed_loop_regazzoni",
      "closed-loop circulation of Regazzoni et al. 2022 (JCP 457:111083): the 3D ventricles lv and rv, elastance "
      "atria, systemic and pulmonary R-L-C arteries and veins, four diode valves",
      {{"R_ar_sys", "kPa s/mm^3", 0.8 * R, pos, "systemic arterial resistance (0.8 mmHg s/mL)"},
       {"C_ar_sys", "mm^3/kPa", 1.2 * C, pos, "systemic arterial compliance (1.2 mL/mmHg)"},
       {"L_ar_sys", "kPa s^2/mm^3", 5e-3 * R, pos, "systemic arterial inertance (5e-3 mmHg s^2/mL)"},
       {"R_ven_sys", "kPa s/mm^3", 0.26 * R, pos, "systemic venous resistance (0.26 mmHg s/mL)"},
       {"C_ven_sys", "mm^3/kPa", 60.0 * C, pos, "systemic venous compliance (60 mL/mmHg)"},
       {"L_ven_sys", "kPa s^2/mm^3", 5e-4 * R, pos, "systemic venous inertance (5e-4 mmHg s^2/mL)"},
       {"R_ar_pul", "kPa s/mm^3", 0.1625 * R, pos, "pulmonary arterial resistance (0.1625 mmHg s/mL)"},
       {"C_ar_pul", "mm^3/kPa", 10.0 * C, pos, "pulmonary arterial compliance (10 mL/mmHg)"},
       {"L_ar_pul", "kPa s^2/mm^3", 5e-4 * R, pos, "pulmonary arterial inertance (5e-4 mmHg s^2/mL)"},
       {"R_ven_pul", "kPa s/mm^3", 0.1625 * R, pos, "pulmonary venous resistance (0.1625 mmHg s/mL)"},
       {"C_ven_pul", "mm^3/kPa", 16.0 * C, pos, "pulmonary venous compliance (16 mL/mmHg)"},
       {"L_ven_pul", "kPa s^2/mm^3", 5e-4 * R, pos, "pulmonary venous inertance (5e-4 mmHg s^2/mL)"},
       {"R_min", "kPa s/mm^3", 0.0075 * R, pos, "a valve's resistance, open (0.0075 mmHg s/mL)"},
       {"R_max", "kPa s/mm^3", 75006.2 * R, pos, "a valve's resistance, closed (75006.2 mmHg s/mL)"},
       {"delta", "kPa", 0.01, pos, "pressure width of a valve's opening (SmoothDiode)"},
       {"EA_la", "kPa/mm^3", 0.07 * E, pos, "left atrium, active elastance (0.07 mmHg/mL)"},
       {"EB_la", "kPa/mm^3", 0.09 * E, pos, "left atrium, passive elastance (0.09 mmHg/mL)"},
       {"V0_la", "mm^3", 4.0 * mL, Range::non_negative(), "left atrium, rest volume (4 mL)"},
       {"EA_ra", "kPa/mm^3", 0.06 * E, pos, "right atrium, active elastance (0.06 mmHg/mL)"},
       {"EB_ra", "kPa/mm^3", 0.07 * E, pos, "right atrium, passive elastance (0.07 mmHg/mL)"},
       {"V0_ra", "mm^3", 4.0 * mL, Range::non_negative(), "right atrium, rest volume (4 mL)"},
       {"T_HB", "s", 0.8, pos, "heartbeat period"},
       {"t_C_atria", "s", 0.8, {}, "onset of the atria's contraction"},
       {"T_C_atria", "s", 0.17, pos, "duration of the atria's contraction"},
       {"T_R_atria", "s", 0.17, pos, "duration of the atria's relaxation"},
       {"p_lv0", "kPa", 0.0, {}, "initial LV pressure"},
       {"p_rv0", "kPa", 0.0, {}, "initial RV pressure"},
       {"V_la0", "mm^3", 65.0 * mL, pos, "initial left atrial volume (65 mL)"},
       {"V_ra0", "mm^3", 65.0 * mL, pos, "initial right atrial volume (65 mL)"},
       {"p_ar_sys0", "kPa", 80.0 * mmHg, {}, "initial systemic arterial pressure (80 mmHg)"},
       {"p_ven_sys0", "kPa", 30.0 * mmHg, {}, "initial systemic venous pressure (30 mmHg)"},
       {"p_ar_pul0", "kPa", 35.0 * mmHg, {}, "initial pulmonary arterial pressure (35 mmHg)"},
       {"p_ven_pul0", "kPa", 24.0 * mmHg, {}, "initial pulmonary venous pressure (24 mmHg)"}});
}

}  // namespace poroheart
