// Isochoric Mooney–Rivlin law, the passive heart tissue of the seed's porous heart (4C
// "CoupMooneyRivlin"/"IsoMooneyRivlin"): Psi = c1 (I1_bar - 3) + c2 (I2_bar - 3), with the
// invariants of C_bar = J^(-2/3) C. Then S_bar = dPsi/dE_bar = 2 c1 I + 2 c2 (I1_bar I - C_bar)
// and S = J^(-2/3) Dev(S_bar) (Holzapfel 2000, eq. 6.89). Needs a volumetric part.
#include <cmath>

#include "core/registry.hpp"
#include "models/tissue/ad_tangent.hpp"
#include "models/tissue/register.hpp"

namespace poroheart {
namespace {

class MooneyRivlinIsochoric : public HyperelasticModel<MooneyRivlinIsochoric> {
 public:
  explicit MooneyRivlinIsochoric(const Params& p) : c1_(p["c1"]), c2_(p["c2"]) {}
  bool isotropic() const override { return true; }

  double energy(const Mat3& E, const TissuePoint&) const {
    const Kinematics<double> k(E);
    const Mat3 Cbar = k.Jm23 * k.C;
    const double I1 = Cbar.trace(), I2 = 0.5 * (I1 * I1 - (Cbar * Cbar).trace());
    return c1_ * (I1 - 3.0) + c2_ * (I2 - 3.0);
  }

  template <class T>
  Mat3T<T> stress(const Mat3T<T>& E, const TissuePoint&) const {
    const Kinematics<T> k(E);
    const Mat3T<T> Cbar = k.Jm23 * k.C;
    const T I1 = Cbar.trace();
    const Mat3T<T> S_bar = (2.0 * c1_ + 2.0 * c2_ * I1) * Mat3T<T>::Identity() - 2.0 * c2_ * Cbar;
    return isochoric_projection(k, S_bar);
  }

 private:
  double c1_, c2_;
};

}  // namespace

void register_mooney_rivlin(Registry<TissueModel>& r) {
  r.add<MooneyRivlinIsochoric>("mooney_rivlin_isochoric",
                               "isochoric Mooney-Rivlin, Psi = c1 (I1_bar - 3) + c2 (I2_bar - 3) (seed)",
                               {{"c1", "kPa", 4000.0, Range::non_negative(), "first coefficient"},
                                {"c2", "kPa", 0.0, Range::non_negative(), "second coefficient"}});
}

}  // namespace poroheart
