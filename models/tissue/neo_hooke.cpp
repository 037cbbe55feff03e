// Neo-Hookean laws.
// Source: Holzapfel, Nonlinear Solid Mechanics (2000), eqs. 6.146 and 6.148:
//   coupled:   W = mu/2 (I1 - 3) - mu ln J + lambda/2 (ln J)^2,
//              S = mu (I - C^-1) + lambda ln J C^-1
//   isochoric: W = mu/2 (I1_bar - 3),  S = mu J^(-2/3) (I - I1/3 C^-1)
// The isochoric form needs a volumetric part (a volumetric_* summand or the mixed formulation).
#include <cmath>

#include "core/registry.hpp"
#include "models/tissue/ad_tangent.hpp"
#include "models/tissue/register.hpp"

namespace poroheart {
namespace {

class NeoHooke : public TissueModel {
 public:
  explicit NeoHooke(const Params& p) : mu_(p["mu"]), lambda_(p["lambda"]) {}

  void evaluate(const TissuePoint& pt, TissueResponse& out) const override {
    const Mat3 E = 0.5 * (pt.F.transpose() * pt.F - Mat3::Identity());
    stress_and_tangent(E, [&](const Mat3T<AD>& e) { return stress<AD>(e); }, out);
    const Kinematics<double> k(E);
    const double lnJ = std::log(k.J);
    out.psi = 0.5 * mu_ * (k.C.trace() - 3.0) - mu_ * lnJ + 0.5 * lambda_ * lnJ * lnJ;
  }

 private:
  double mu_, lambda_;
  template <class T>
  Mat3T<T> stress(const Mat3T<T>& E) const {
    using std::log;
    const Kinematics<T> k(E);
    return mu_ * (Mat3T<T>::Identity() - k.Cinv) + lambda_ * log(k.J) * k.Cinv;
  }
};

class NeoHookeIsochoric : public TissueModel {
 public:
  explicit NeoHookeIsochoric(const Params& p) : mu_(p["mu"]) {}

  void evaluate(const TissuePoint& pt, TissueResponse& out) const override {
    const Mat3 E = 0.5 * (pt.F.transpose() * pt.F - Mat3::Identity());
    stress_and_tangent(E, [&](const Mat3T<AD>& e) { return stress<AD>(e); }, out);
    const Kinematics<double> k(E);
    out.psi = 0.5 * mu_ * (std::pow(k.J, -2.0 / 3.0) * k.C.trace() - 3.0);
  }

 private:
  double mu_;
  template <class T>
  Mat3T<T> stress(const Mat3T<T>& E) const {
    const Kinematics<T> k(E);
    return isochoric_projection(k, Mat3T<T>(mu_ * Mat3T<T>::Identity()));
  }
};

}  // namespace

void register_neo_hooke(Registry<TissueModel>& r) {
  r.add<NeoHooke>("neo_hooke", "compressible Neo-Hooke, W = mu/2 (I1-3) - mu ln J + lambda/2 (ln J)^2",
                  {{"mu", "kPa", 1.0, Range::positive(), "shear modulus"},
                   {"lambda", "kPa", 1.0, Range::non_negative(), "first Lame parameter"}});
  r.add<NeoHookeIsochoric>("neo_hooke_isochoric", "isochoric Neo-Hooke, W = mu/2 (I1_bar - 3)",
                           {{"mu", "kPa", 1.0, Range::positive(), "shear modulus"}});
}

}  // namespace poroheart
