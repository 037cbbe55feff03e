// Saint Venant–Kirchhoff law (Holzapfel, Nonlinear Solid Mechanics (2000), eq. 6.151):
//   W = lambda/2 (tr E)^2 + mu tr(E^2),  S = lambda tr(E) I + 2 mu E,  dS/dE = lambda I(x)I + 2 mu I.
// Linear in E, so only for moderate strains (it softens without bound in compression).
#include "core/registry.hpp"
#include "models/tissue/register.hpp"

namespace poroheart {
namespace {

class SaintVenantKirchhoff : public TissueModel {
 public:
  explicit SaintVenantKirchhoff(const Params& p) : mu_(p["mu"]), lambda_(p["lambda"]) {}
  bool isotropic() const override { return true; }

  void evaluate(const TissuePoint& pt, TissueResponse& out) const override {
    const Mat3 E = 0.5 * (pt.F.transpose() * pt.F - Mat3::Identity());
    out.S = lambda_ * E.trace() * Mat3::Identity() + 2.0 * mu_ * E;
    out.psi = 0.5 * lambda_ * E.trace() * E.trace() + mu_ * (E * E).trace();
    if (!pt.tangent) return;
    out.dS_dE.setZero();
    out.dS_dE.topLeftCorner<3, 3>().setConstant(lambda_);
    for (int i = 0; i < 3; ++i) out.dS_dE(i, i) += 2.0 * mu_;
    for (int i = 3; i < 6; ++i) out.dS_dE(i, i) = mu_;  // engineering shear: S_12 = 2 mu E_12 = mu gamma_12
  }

 private:
  double mu_, lambda_;
};

}  // namespace

void register_saint_venant_kirchhoff(Registry<TissueModel>& r) {
  r.add<SaintVenantKirchhoff>("saint_venant_kirchhoff", "W = lambda/2 (tr E)^2 + mu tr(E^2)",
                              {{"mu", "kPa", 1.0, Range::positive(), "shear modulus"},
                               {"lambda", "kPa", 1.0, Range::non_negative(), "first Lame parameter"}});
}

}  // namespace poroheart
