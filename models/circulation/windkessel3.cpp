// Three-element Windkessel (Westerhof et al., Med Biol Eng Comput 47 (2009) 131): the
// cavity ejects Q = -dV/dt through the characteristic impedance Z_c into a compliance C in
// parallel with the peripheral resistance R_p to p_ref. States: the cavity pressure p and the
// compliance's pressure p_c; the resistor's Q = (p - p_c)/Z_c is a flow of both balances:
//   d/dt V + (p - p_c)/Z_c = 0,
//   d/dt (C p_c) + (p_c - p_ref)/R_p - (p - p_c)/Z_c = 0.
// (Written so, no algebraic relation is theta-weighted: p is set by the cavity's wall.)
#include "models/circulation/register.hpp"

namespace poroheart {
namespace {

class Windkessel3 : public CirculationByAD<Windkessel3> {
 public:
  explicit Windkessel3(const Params& p)
      : Z_(p["Z_c"]), R_(p["R_p"]), C_(p["C"]), p_ref_(p["p_ref"]), p0_(p["p0"]) {}
  std::vector<std::string> cavities() const override { return {"cavity"}; }
  std::vector<CirculationState> states() const override {
    return {{"p_cavity", "kPa", p0_}, {"p_c", "kPa", p0_}};
  }
  std::vector<int> cavity_pressures() const override { return {0}; }

  template <class T>
  void equations(double, const T* y, const T* V, T* q, T* f) const {
    const T Q = (y[0] - y[1]) / Z_;
    q[0] = V[0];
    f[0] = Q;
    q[1] = C_ * y[1];
    f[1] = (y[1] - p_ref_) / R_ - Q;
  }

 private:
  double Z_, R_, C_, p_ref_, p0_;
};

}  // namespace

void register_windkessel3(Registry<CirculationModel>& r) {
  r.add<Windkessel3>("windkessel3", "three-element Windkessel: Z_c in series with C || R_p to p_ref",
                     {{"Z_c", "kPa s/mm^3", 1.0e-5, Range::positive(), "characteristic impedance"},
                      {"R_p", "kPa s/mm^3", 1.0e-4, Range::positive(), "peripheral resistance"},
                      {"C", "mm^3/kPa", 1.0e4, Range::positive(), "compliance"},
                      {"p_ref", "kPa", 0.0, {}, "reference (venous) pressure"},
                      {"p0", "kPa", 0.0, {}, "initial pressure (cavity and compliance)"}});
}

}  // namespace poroheart
