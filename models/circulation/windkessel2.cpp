// Two-element Windkessel (Frank 1899; reviewed by Westerhof et al., Med Biol Eng Comput 47 (2009)
// 131): the cavity ejects Q = -dV/dt into a compliance C in parallel with a peripheral
// resistance R to the reference pressure p_ref, and the cavity's pressure is the compliance's:
//   C dp/dt + (p - p_ref) / R = -dV/dt,   i.e.   d/dt (C p + V) + (p - p_ref) / R = 0.
#include "models/circulation/register.hpp"

namespace poroheart {
namespace {

class Windkessel2 : public CirculationByAD<Windkessel2> {
 public:
  explicit Windkessel2(const Params& p) : R_(p["R"]), C_(p["C"]), p_ref_(p["p_ref"]), p0_(p["p0"]) {}
  std::vector<std::string> cavities() const override { return {"cavity"}; }
  std::vector<CirculationState> states() const override { return {{"p_cavity", "kPa", p0_}}; }
  std::vector<int> cavity_pressures() const override { return {0}; }

  template <class T>
  void equations(double, const T* y, const T* V, T* q, T* f) const {
    q[0] = C_ * y[0] + V[0];
    f[0] = (y[0] - p_ref_) / R_;
  }

 private:
  double R_, C_, p_ref_, p0_;
};

}  // namespace

void register_windkessel2(Registry<CirculationModel>& r) {
  r.add<Windkessel2>("windkessel2", "two-element Windkessel: C dp/dt + (p - p_ref)/R = -dV/dt",
                     {{"R", "kPa s/mm^3", 1.0e-4, Range::positive(), "peripheral resistance"},
                      {"C", "mm^3/kPa", 1.0e4, Range::positive(), "compliance"},
                      {"p_ref", "kPa", 0.0, {}, "reference (venous) pressure"},
                      {"p0", "kPa", 0.0, {}, "initial cavity pressure"}});
}

}  // namespace poroheart
