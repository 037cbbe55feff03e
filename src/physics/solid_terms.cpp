#include "physics/solid_terms.hpp"

namespace poroheart {
namespace {

Vec6 to_voigt(const Mat3& S) {
  Vec6 v;
  v << S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(1, 2), S(0, 2);
  return v;
}

}  // namespace

// In the Voigt form with engineering-shear columns, D(ij, kl) = dS_p_ij/dE_kl with
// I_{C^-1}_ijkl = (C^-1_ik C^-1_jl + C^-1_il C^-1_jk) / 2.
void add_pressure_stress(const PointKinematics& k, double p, bool tangent, TissueResponse& stress) {
  static const int index[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};
  const Mat3& Ci = k.C_inv;
  stress.S += -p * k.J * Ci;
  if (!tangent) return;
  for (int I = 0; I < 6; ++I)
    for (int K = 0; K < 6; ++K) {
      const int i = index[I][0], j = index[I][1], m = index[K][0], l = index[K][1];
      stress.dS_dE(I, K) += -p * k.J * (Ci(i, j) * Ci(m, l) - (Ci(i, m) * Ci(j, l) + Ci(i, l) * Ci(j, m)));
    }
}

void stress_divergence(const PointKinematics& k, const TissueResponse& stress, double w, int ncomp, bool tangent,
                       SolidCellOutput& out) {
  const int n = static_cast<int>(k.grad.rows()), nu = n * ncomp;
  out.R.head(nu).noalias() += w * (k.B.transpose() * to_voigt(stress.S));
  if (!tangent) return;
  const StrainMatrix DB = stress.dS_dE * k.B;
  out.K.topLeftCorner(nu, nu).noalias() += w * k.B.transpose().lazyProduct(DB);
  // Geometric stiffness: (Grad N_a . S Grad N_b) I.
  const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxNodes, 3> gS = k.grad * stress.S;
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxNodes, kMaxNodes> GS =
      gS.lazyProduct(k.grad.transpose());
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < ncomp; ++c) out.K(a * ncomp + c, b * ncomp + c) += w * GS(a, b);
}

void volume_change_gradient(const PointKinematics& k, DofVector& dJ_du) {
  const Vec6 JCinv = k.J * to_voigt(k.C_inv);
  dJ_du.noalias() = k.B.transpose() * JCinv;
}

void pressure_coupling(const DofVector& dJ_du, const Eigen::VectorXd& N, double w, SolidCellOutput& out) {
  out.K.topRightCorner(dJ_du.size(), N.size()).noalias() -= w * dJ_du * N.transpose();
}

void incompressibility(double J, const DofVector& dJ_du, const Eigen::VectorXd& N, double w, bool tangent,
                       SolidCellOutput& out) {
  out.R.tail(N.size()) -= w * (J - 1.0) * N;
  if (tangent) out.K.bottomLeftCorner(N.size(), dJ_du.size()).noalias() -= (w * dJ_du * N.transpose()).transpose();
}

}  // namespace poroheart
