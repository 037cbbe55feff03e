// Volumetric penalty of the seed's heart tissue (4C "VolPenalty"):
//   W = eps (J^gamma + J^(-gamma) - 2),  S = J W'(J) C^-1,  W'(J) = eps gamma (J^(gamma-1) - J^(-gamma-1)).
#include <cmath>

#include "core/registry.hpp"
#include "models/tissue/ad_tangent.hpp"
#include "models/tissue/register.hpp"

namespace poroheart {
namespace {

class VolumetricPenalty : public TissueModel {
 public:
  explicit VolumetricPenalty(const Params& p) : eps_(p["eps"]), gamma_(p["gamma"]) {}

  void evaluate(const TissuePoint& pt, TissueResponse& out) const override {
    const Mat3 E = 0.5 * (pt.F.transpose() * pt.F - Mat3::Identity());
    stress_and_tangent(E, [&](const Mat3T<AD>& e) { return stress<AD>(e); }, out);
    const double J = pt.F.determinant();
    out.psi = eps_ * (std::pow(J, gamma_) + std::pow(J, -gamma_) - 2.0);
  }
  bool volumetric() const override { return true; }

 private:
  double eps_, gamma_;
  template <class T>
  Mat3T<T> stress(const Mat3T<T>& E) const {
    using std::pow;
    const Kinematics<T> k(E);
    const T dW = eps_ * gamma_ * (pow(k.J, gamma_ - 1.0) - pow(k.J, -gamma_ - 1.0));
    return (k.J * dW) * k.Cinv;
  }
};

}  // namespace

void register_volumetric_penalty(Registry<TissueModel>& r) {
  r.add<VolumetricPenalty>("volumetric_penalty", "W = eps (J^gamma + J^-gamma - 2) (seed, 4C VolPenalty)",
                           {{"eps", "kPa", 1.0e4, Range::positive(), "penalty parameter"},
                            {"gamma", "-", 1.0, Range::positive(), "exponent"}});
}

}  // namespace poroheart
