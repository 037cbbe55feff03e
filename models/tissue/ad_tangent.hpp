#pragma once
// Tangents by forward-mode automatic differentiation (Eigen's AutoDiffScalar): a model writes
// its stress S(E) once, as a template over the scalar type, and gets the exact dS/dE.
// This removes the hand-derived tangent as a source of error; tests still compare it with
// finite differences.
#include <cmath>
#include <type_traits>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "models/tissue_model.hpp"

namespace poroheart {

using AD = Eigen::AutoDiffScalar<Vec6>;
template <class T>
using Mat3T = Eigen::Matrix<T, 3, 3>;

// Fills S = stress(E) and, when `tangent`, dS/dE from stress(E) on Voigt-seeded AD scalars
// (`stress` is generic over the scalar type). S always comes from the evaluation in doubles:
// the value part of the AD evaluation rounds differently (Eigen vectorises sums of doubles, not
// of AD scalars), and the residual must not depend on whether a tangent was asked for.
template <class StressFn>
void stress_and_tangent(const Mat3& E, bool tangent, StressFn&& stress, TissueResponse& out) {
  out.S = stress(E);
  if (!tangent) return;
  Mat3T<AD> Ead;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int v = voigt_index(i, j);
      // Engineering shear: E_ij = gamma_ij / 2, so dE_ij/dgamma_ij = 1/2.
      Ead(i, j) = AD(E(i, j), Vec6::Unit(v) * (i == j ? 1.0 : 0.5));
    }
  const Mat3T<AD> S = stress(Ead);
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) out.dS_dE.row(voigt_index(i, j)) = S(i, j).derivatives().transpose();
}

// Right Cauchy–Green tensor, its determinant's square root J, J^(-2/3) = det(C)^(-1/3) (the
// isochoric scaling) and C^-1, from E.
template <class T>
struct Kinematics {
  Mat3T<T> C, Cinv;
  T J, Jm23;
  explicit Kinematics(const Mat3T<T>& E) {
    using std::pow;
    using std::sqrt;
    C = 2.0 * E + Mat3T<T>::Identity();
    const T detC = C.determinant();
    J = sqrt(detC);
    if constexpr (std::is_same_v<T, double>) Jm23 = 1.0 / std::cbrt(detC);  // cheaper than pow
    else Jm23 = pow(detC, -1.0 / 3.0);                                       // AD scalars have no cbrt
    Cinv = C.inverse();
  }
};

// Isochoric projection (Holzapfel 2000, eq. 6.89): S_iso = J^(-2/3) Dev(S_bar),
// Dev(A) = A - 1/3 (A : C) C^-1, where S_bar = dW/dE_bar and E_bar = (J^(-2/3) C - I) / 2.
template <class T>
Mat3T<T> isochoric_projection(const Kinematics<T>& k, const Mat3T<T>& S_bar) {
  const T trace_SC = (S_bar.cwiseProduct(k.C)).sum();
  return k.Jm23 * (S_bar - (trace_SC / 3.0) * k.Cinv);
}

template <class T>
Mat3T<T> isochoric_green_strain(const Kinematics<T>& k) {
  return 0.5 * (k.Jm23 * k.C - Mat3T<T>::Identity());
}

// Rotation into the fiber frame: R = [f s n] (columns), E_frame = R^T E R.
inline Mat3 frame_rotation(const FiberFrame& fr) {
  Mat3 R;
  R.col(0) = fr.f;
  R.col(1) = fr.s;
  R.col(2) = fr.n;
  return R;
}

// The base of a hyperelastic summand written as its law and nothing else: the stress S(E) as a
// template over the scalar type (AD gives the tangent) and the stored energy psi(E), both of the
// Green strain E = (F^T F - I)/2 and the point (its fiber frame). evaluate() does the rest.
template <class Law>
class HyperelasticModel : public TissueModel {
 public:
  void evaluate(const TissuePoint& pt, TissueResponse& out) const override {
    const Law& law = static_cast<const Law&>(*this);
    const Mat3 E = 0.5 * (pt.F.transpose() * pt.F - Mat3::Identity());
    stress_and_tangent(E, pt.tangent, [&](const auto& e) { return law.stress(e, pt); }, out);
    if (pt.energy) out.psi = law.energy(E, pt);
  }
};

}  // namespace poroheart
