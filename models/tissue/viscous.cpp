// Coupled viscous pseudo-potential of the seed's heart tissue (4C "CoupViscous" style):
//   Psi_v = eta/8 tr(Cdot^2),  S_v = 2 dPsi_v/dCdot = eta/2 Cdot,
// with the rate from the last committed state, Cdot = (C - C_n) / dt (backward Euler).
// History: C_n (6 values, Voigt order). Without history or time step (dt = 0) S_v = 0.
#include "core/registry.hpp"
#include "models/tissue_model.hpp"
#include "models/tissue/register.hpp"

namespace poroheart {
namespace {

Mat3 from_voigt(std::span<const double> v) {
  Mat3 m;
  m << v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2];
  return m;
}

class Viscous : public TissueModel {
 public:
  explicit Viscous(const Params& p) : eta_(p["eta"]) {}
  bool isotropic() const override { return true; }

  int state_size() const override { return 6; }
  void initial_state(std::span<double> s) const override {
    const double identity[6] = {1, 1, 1, 0, 0, 0};
    std::copy(identity, identity + 6, s.begin());
  }

  void evaluate(const TissuePoint& pt, TissueResponse& out) const override {
    const Mat3 C = pt.F.transpose() * pt.F;
    if (pt.state.size() == 6) {
      const double c[6] = {C(0, 0), C(1, 1), C(2, 2), C(0, 1), C(1, 2), C(0, 2)};
      std::copy(c, c + 6, pt.state.begin());
    }
    out.S.setZero();
    if (pt.tangent) out.dS_dE.setZero();
    out.psi = 0.0;  // a dissipation potential, not stored energy
    if (pt.state_n.size() != 6 || !(pt.dt > 0.0)) return;
    // S_v is linear in E (C = 2 E + I): dS_ij/dE_kl = eta/dt on each component, i.e. eta/dt on
    // the normal Voigt entries and eta/(2 dt) on the engineering shears (closed form, no AD).
    const Mat3 Cdot = (C - from_voigt(pt.state_n)) / pt.dt;
    out.S = 0.5 * eta_ * Cdot;
    if (!pt.tangent) return;
    const double d = eta_ / pt.dt;
    out.dS_dE.diagonal() << d, d, d, 0.5 * d, 0.5 * d, 0.5 * d;
  }

 private:
  double eta_;
};

}  // namespace

void register_viscous(Registry<TissueModel>& r) {
  r.add<Viscous>("viscous", "viscous pseudo-potential Psi_v = eta/8 tr(Cdot^2), Cdot = (C - C_n)/dt (seed)",
                 {{"eta", "kPa s", 0.035, Range::non_negative(), "viscosity"}});
}

}  // namespace poroheart
