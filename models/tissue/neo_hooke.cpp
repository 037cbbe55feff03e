// Neo-Hookean laws.
// Source: Holzapfel, Nonlinear Solid Mechanics (2000), eqs. 6.146 and 6.148:
//   coupled:   W = mu/2 (I1 - 3) - mu ln J + lambda/2 (ln J)^2,
//              S = mu (I - C^-1) + lambda ln J C^-1
//   isochoric: W = mu/2 (I1_bar - 3),  S = mu J^(-2/3) (I - I1/3 C^-1)
//   beta form: W = c (I1 - 3) + c/beta (J^(-2 beta) - 1),  S = 2c (I - J^(-2 beta) C^-1),
//              c = E / (4 (1 + nu)), beta = nu / (1 - 2 nu) (Blatz & Ko 1962 / Ogden 1972 compressible
//              form; 4C's ELAST_CoupNeoHooke with YOUNG, NUE), linearising to Hooke's law with E, nu.
// The isochoric form needs a volumetric part (a volumetric_* summand or the mixed formulation).
#include <cmath>

#include "core/registry.hpp"
#include "models/tissue/ad_tangent.hpp"
#include "models/tissue/register.hpp"

namespace poroheart {
namespace {

class NeoHooke : public HyperelasticModel<NeoHooke> {
 public:
  explicit NeoHooke(const Params& p) : mu_(p["mu"]), lambda_(p["lambda"]) {}
  bool isotropic() const override { return true; }

  double energy(const Mat3& E, const TissuePoint&) const {
    const Kinematics<double> k(E);
    const double lnJ = std::log(k.J);
    return 0.5 * mu_ * (k.C.trace() - 3.0) - mu_ * lnJ + 0.5 * lambda_ * lnJ * lnJ;
  }

  template <class T>
  Mat3T<T> stress(const Mat3T<T>& E, const TissuePoint&) const {
    using std::log;
    const Kinematics<T> k(E);
    return mu_ * (Mat3T<T>::Identity() - k.Cinv) + lambda_ * log(k.J) * k.Cinv;
  }

 private:
  double mu_, lambda_;
};

class NeoHookeIsochoric : public HyperelasticModel<NeoHookeIsochoric> {
 public:
  explicit NeoHookeIsochoric(const Params& p) : mu_(p["mu"]) {}
  bool isotropic() const override { return true; }

  double energy(const Mat3& E, const TissuePoint&) const {
    const Kinematics<double> k(E);
    return 0.5 * mu_ * (k.Jm23 * k.C.trace() - 3.0);
  }

  template <class T>
  Mat3T<T> stress(const Mat3T<T>& E, const TissuePoint&) const {
    const Kinematics<T> k(E);
    return isochoric_projection(k, Mat3T<T>(mu_ * Mat3T<T>::Identity()));
  }

 private:
  double mu_;
};

class NeoHookeBeta : public HyperelasticModel<NeoHookeBeta> {
 public:
  explicit NeoHookeBeta(const Params& p)
      : c_(p["E"] / (4.0 * (1.0 + p["nu"]))), beta_(p["nu"] / (1.0 - 2.0 * p["nu"])) {}
  bool isotropic() const override { return true; }

  double energy(const Mat3& E, const TissuePoint&) const {
    const Kinematics<double> k(E);
    return c_ * (k.C.trace() - 3.0) + c_ / beta_ * (std::pow(k.J, -2.0 * beta_) - 1.0);
  }

  template <class T>
  Mat3T<T> stress(const Mat3T<T>& E, const TissuePoint&) const {
    using std::pow;
    const Kinematics<T> k(E);
    return 2.0 * c_ * (Mat3T<T>::Identity() - pow(k.J, -2.0 * beta_) * k.Cinv);
  }

 private:
  double c_, beta_;
};

}  // namespace

void register_neo_hooke(Registry<TissueModel>& r) {
  r.add<NeoHooke>("neo_hooke", "compressible Neo-Hooke, W = mu/2 (I1-3) - mu ln J + lambda/2 (ln J)^2",
                  {{"mu", "kPa", 1.0, Range::positive(), "shear modulus"},
                   {"lambda", "kPa", 1.0, Range::non_negative(), "first Lame parameter"}});
  r.add<NeoHookeIsochoric>("neo_hooke_isochoric", "isochoric Neo-Hooke, W = mu/2 (I1_bar - 3)",
                           {{"mu", "kPa", 1.0, Range::positive(), "shear modulus"}});
  r.add<NeoHookeBeta>("neo_hooke_beta", "W = c (I1-3) + c/beta (J^-2beta - 1) from E, nu (4C CoupNeoHooke)",
                      {{"E", "kPa", 1.0, Range::positive(), "Young's modulus (small strain)"},
                       {"nu", "-", 0.3, {-1.0, 0.5, true, true}, "Poisson's ratio (small strain)"}});
}

}  // namespace poroheart
