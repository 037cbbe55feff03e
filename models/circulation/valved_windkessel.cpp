// One ventricle between a prescribed atrial pressure and a two-element Windkessel, through two
// valves (the four phases of a beat: filling, isovolumic contraction, ejection, isovolumic
// relaxation, as in the single-ventricle models of Kerckhoffs et al., Ann Biomed Eng 35 (2007)
// 1, and the valves of Regazzoni et al., J Comput Phys 457 (2022) 111083, smoothed).
// The mitral valve passes Q_mv = G_mv(p_at - p) (p_at - p) into the cavity, the aortic valve
// Q_av = G_av(p - p_ar) (p - p_ar) into the arterial compliance C, which drains through R_p to
// p_ref (SmoothDiode, models/circulation/ad_terms.hpp). States: the cavity pressure p and p_ar:
//   dV/dt = Q_mv - Q_av                  ->  d/dt V + (Q_av - Q_mv) = 0,
//   C dp_ar/dt = Q_av - (p_ar - p_ref)/R_p  ->  d/dt (C p_ar) + (p_ar - p_ref)/R_p - Q_av = 0.
#include "models/circulation/register.hpp"

namespace poroheart {
namespace {

class ValvedWindkessel : public CirculationByAD<ValvedWindkessel> {
 public:
  explicit ValvedWindkessel(const Params& p)
      : mitral_{p["R_mv"], p["R_closed"], p["delta"]}, aortic_{p["R_av"], p["R_closed"], p["delta"]},
        R_(p["R_p"]), C_(p["C"]), p_ref_(p["p_ref"]), p_at_(p["p_atrium"]), p0_(p["p0"]), p_ar0_(p["p_ar0"]) {}
  std::vector<std::string> cavities() const override { return {"cavity"}; }
  std::vector<CirculationState> states() const override { return {{"p_cavity", "kPa", p0_}, {"p_ar", "kPa", p_ar0_}}; }
  std::vector<int> cavity_pressures() const override { return {0}; }

  template <class T>
  void equations(double, const T* y, const T* V, T* q, T* f) const {
    const T dp_mv = p_at_ - y[0], dp_av = y[0] - y[1];
    const T Q_mv = mitral_.flow(dp_mv);
    const T Q_av = aortic_.flow(dp_av);
    q[0] = V[0];
    f[0] = Q_av - Q_mv;
    q[1] = C_ * y[1];
    f[1] = (y[1] - p_ref_) / R_ - Q_av;
  }

 private:
  SmoothDiode mitral_, aortic_;
  double R_, C_, p_ref_, p_at_, p0_, p_ar0_;
};

}  // namespace

void register_valved_windkessel(Registry<CirculationModel>& r) {
  r.add<ValvedWindkessel>(
      "valved_windkessel",
      "a ventricle filled from a prescribed atrial pressure through the mitral valve, ejecting through the aortic "
      "valve into a two-element Windkessel (smooth-diode valves)",
      {{"p_atrium", "kPa", 1.0, {}, "atrial (filling) pressure"},
       {"R_mv", "kPa s/mm^3", 1.0e-6, Range::positive(), "mitral valve resistance, open"},
       {"R_av", "kPa s/mm^3", 1.0e-6, Range::positive(), "aortic valve resistance, open"},
       {"R_closed", "kPa s/mm^3", 1.0, Range::positive(), "either valve's resistance, closed"},
       {"delta", "kPa", 0.01, Range::positive(), "pressure width of a valve's opening"},
       {"R_p", "kPa s/mm^3", 1.0e-4, Range::positive(), "peripheral resistance"},
       {"C", "mm^3/kPa", 1.0e4, Range::positive(), "arterial compliance"},
       {"p_ref", "kPa", 0.0, {}, "reference (venous) pressure"},
       {"p0", "kPa", 0.0, {}, "initial cavity pressure"},
       {"p_ar0", "kPa", 10.0, {}, "initial arterial pressure"}});
}

}  // namespace poroheart
