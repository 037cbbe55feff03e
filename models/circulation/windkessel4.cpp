// Four-element Windkessel with a serial inertance (Stergiopulos et al., Am J Physiol 276 (1999)
// H81; 4C's `4elementwindkessel`): the cavity's outflow q passes the characteristic impedance
// Z_c and the inertance L in series, then a compliance C in parallel with R_p to p_ref:
//   C dp/dt + (p - p_ref)/R_p - (1 + Z_c/R_p) q - (C Z_c + L/R_p) dq/dt - L C d^2q/dt^2 = 0,
// q = -dV/dt, written with the states p (cavity), p_c (compliance) and q as
//   d/dt V + q = 0,
//   d/dt (L q) + Z_c q + p_c - p = 0,
//   d/dt (C p_c) + (p_c - p_ref)/R_p - q = 0.
#include "models/circulation/register.hpp"

namespace poroheart {
namespace {

class Windkessel4 : public CirculationByAD<Windkessel4> {
 public:
  explicit Windkessel4(const Params& p)
      : Z_(p["Z_c"]), L_(p["L"]), R_(p["R_p"]), C_(p["C"]), p_ref_(p["p_ref"]), p0_(p["p0"]) {}
  std::vector<std::string> cavities() const override { return {"cavity"}; }
  std::vector<CirculationState> states() const override {
    return {{"p_cavity", "kPa", p0_}, {"p_c", "kPa", p0_}, {"q", "mm^3/s", 0.0}};
  }
  std::vector<int> cavity_pressures() const override { return {0}; }

  template <class T>
  void equations(double, const T* y, const T* V, T* q, T* f) const {
    q[0] = V[0];
    f[0] = y[2];
    q[1] = L_ * y[2];
    f[1] = Z_ * y[2] + y[1] - y[0];
    q[2] = C_ * y[1];
    f[2] = (y[1] - p_ref_) / R_ - y[2];
  }

 private:
  double Z_, L_, R_, C_, p_ref_, p0_;
};

}  // namespace

void register_windkessel4(Registry<CirculationModel>& r) {
  r.add<Windkessel4>("windkessel4", "four-element Windkessel: Z_c and L in series, then C || R_p to p_ref",
                     {{"Z_c", "kPa s/mm^3", 1.0e-5, Range::non_negative(), "characteristic impedance"},
                      {"L", "kPa s^2/mm^3", 1.0e-7, Range::non_negative(), "inertance"},
                      {"R_p", "kPa s/mm^3", 1.0e-4, Range::positive(), "peripheral resistance"},
                      {"C", "mm^3/kPa", 1.0e4, Range::non_negative(), "compliance"},
                      {"p_ref", "kPa", 0.0, {}, "reference (venous) pressure"},
                      {"p0", "kPa", 0.0, {}, "initial pressure (cavity and compliance)"}});
}

}  // namespace poroheart
