// Simo–Taylor 1991 volumetric function (CMAME 85, 273–310):
//   W = kappa/4 (J^2 - 1 - 2 ln J),  S = J W'(J) C^-1 = kappa/2 (J^2 - 1) C^-1.
#include <cmath>

#include "core/registry.hpp"
#include "models/tissue/ad_tangent.hpp"
#include "models/tissue/register.hpp"

namespace poroheart {
namespace {

class VolumetricST91 : public HyperelasticModel<VolumetricST91> {
 public:
  explicit VolumetricST91(const Params& p) : kappa_(p["kappa"]) {}
  bool isotropic() const override { return true; }

  bool volumetric() const override { return true; }

  template <class T>
  Mat3T<T> stress(const Mat3T<T>& E, const TissuePoint&) const {
    const Kinematics<T> k(E);
    return (0.5 * kappa_ * (k.J * k.J - 1.0)) * k.Cinv;
  }
  double energy(const Mat3&, const TissuePoint& pt) const {
    const double J = pt.F.determinant();
    return 0.25 * kappa_ * (J * J - 1.0 - 2.0 * std::log(J));
  }

 private:
  double kappa_;
};

}  // namespace

void register_volumetric_st91(Registry<TissueModel>& r) {
  r.add<VolumetricST91>("volumetric_st91", "W = kappa/4 (J^2 - 1 - 2 ln J) (Simo-Taylor 1991)",
                        {{"kappa", "kPa", 1.0e3, Range::positive(), "bulk modulus"}});
}

}  // namespace poroheart
