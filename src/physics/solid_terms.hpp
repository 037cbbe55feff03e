#pragma once
// The terms of the solid's weak form at one quadrature point, one kernel per term, each adding
// its part of the cell residual R and tangent K (element dofs: the nu displacement dofs, node by
// node, then the np pressures). The cell loop (solid_element.cpp) computes the point's kinematics
// once and calls the terms its formulation has. The kernels are inline, as libCEED's QFunctions
// are headers: the cell loop compiles as one function.
#include "physics/point_kinematics.hpp"

namespace poroheart {

using ElementVector = Eigen::VectorXd;
using ElementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct SolidCellOutput {
  ElementVector R;
  ElementMatrix K;
  double min_J = 1.0;       // smallest det F over the quadrature points
  bool porosity_ok = true;  // false: a point has no porosity in (0, 1)
};

namespace detail {

inline Vec6 to_voigt(const Mat3& S) {
  Vec6 v;
  v << S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(1, 2), S(0, 2);
  return v;
}

}  // namespace detail

// The stress of a pressure field p, S_p = -p J C^-1, and its tangent (Holzapfel 2000,
// eq. 6.166): dS_p/dE = -p J (C^-1 (x) C^-1 - 2 I_{C^-1}), in the Voigt form with
// engineering-shear columns D(ij, kl) = dS_p_ij/dE_kl, I_{C^-1}_ijkl = (C^-1_ik C^-1_jl +
// C^-1_il C^-1_jk) / 2. Added to `stress`.
inline void add_pressure_stress(const PointKinematics& k, double p, bool tangent, TissueResponse& stress) {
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

// Divergence of the stress (Bonet & Wood eqs. 9.15, 9.44): with the point weight w (quadrature
// weight times reference volume),
//   R_a += w B_a^T S = w F S Grad N_a,   K_ab += w [B_a^T D B_b + (Grad N_a . S Grad N_b) I].
// The residual is taken in its first-Piola form (F S Grad N_a, 9 products per node), which needs
// no B: k.B is only read (and only computed) for the tangent.
inline void stress_divergence(const PointKinematics& k, const TissueResponse& stress, double w, int ncomp,
                              bool tangent, SolidCellOutput& out) {
  const int n = static_cast<int>(k.grad.rows()), nu = n * ncomp;
  const Mat3 P = w * k.F * stress.S;
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out.R.data(), n, ncomp) +=
      (k.grad * P.transpose()).leftCols(ncomp);
  if (!tangent) return;
  StrainMatrix DB(6, nu);
  DB.noalias() = w * stress.dS_dE * k.B;
  // Geometric stiffness: (Grad N_a . S Grad N_b) I.
  const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxNodes, 3> gS = w * k.grad * stress.S;
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxNodes, kMaxNodes> GS =
      gS.lazyProduct(k.grad.transpose());
  if (ncomp != 3) {
    out.K.topLeftCorner(nu, nu).noalias() += k.B.transpose().lazyProduct(DB);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < ncomp; ++c) out.K(a * ncomp + c, b * ncomp + c) += GS(a, b);
    return;
  }
  // 3D, node block by node block (fixed 6 x 3 blocks of B). A tangent with the major symmetry of a
  // hyperelastic law (D = D^T) gives K_ba = K_ab^T: only the blocks b >= a are computed.
  const bool symmetric = stress.dS_dE.isApprox(stress.dS_dE.transpose(), 1e-14);
  for (int a = 0; a < n; ++a)
    for (int b = symmetric ? a : 0; b < n; ++b) {
      Mat3 K_ab = k.B.middleCols<3>(3 * a).transpose() * DB.middleCols<3>(3 * b);
      K_ab.diagonal().array() += GS(a, b);
      out.K.block<3, 3>(3 * a, 3 * b) += K_ab;
      if (symmetric && b != a) out.K.block<3, 3>(3 * b, 3 * a) += K_ab.transpose();
    }
}

// dJ/du = B^T (J C^-1) in Voigt form: how the volume change follows the displacement dofs.
inline void volume_change_gradient(const PointKinematics& k, DofVector& dJ_du) {
  const Vec6 JCinv = k.J * detail::to_voigt(k.C_inv);
  dJ_du.noalias() = k.B.transpose() * JCinv;
}

// The pressure's work in the displacement rows, -int p J C^-1 : dE, linearised in p, at one point:
//   K_u,p = -w dJ/du N^T  (N: the pressure's shape functions at the point).
using CouplingBlock = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 3 * kMaxNodes, kMaxNodes>;
inline void pressure_coupling(const DofVector& dJ_du, const Eigen::VectorXd& N, double w, CouplingBlock& K_up) {
  K_up.noalias() = -w * dJ_du * N.transpose();
}

inline void add_pressure_coupling(const CouplingBlock& K_up, SolidCellOutput& out) {
  out.K.topRightCorner(K_up.rows(), K_up.cols()) += K_up;
}

// The incompressibility constraint of the mixed formulation (Pi = W - p (J - 1)):
//   R_p -= w (J - 1) N,   and with the point's coupling block K_p,u = K_u,p^T (symmetric form).
inline void incompressibility(double J, const Eigen::VectorXd& N, double w, const CouplingBlock* K_up,
                              SolidCellOutput& out) {
  out.R.tail(N.size()) -= w * (J - 1.0) * N;
  if (K_up) out.K.bottomLeftCorner(K_up->cols(), K_up->rows()) += K_up->transpose();
}

// Equal-order (P1-P1, Q1-Q1) stabilisation of the mixed formulation by polynomial pressure
// projection (Dohrmann & Bochev, Int. J. Numer. Meth. Fluids 46 (2004) 183, eq. 12, for both
// element pairs; at finite strain as in the reference configuration): the cell's
// -(1/mu) int (p - Pi0 p)(q - Pi0 q) dV, Pi0 the cell mean, mu the shear modulus. It vanishes for
// a pressure constant on the cell and fixes the inf-sup deficit of linear u with linear p. With
// M_ab = int N_a N_b and m_a = int N_a over the cell (volume V):
//   S = M - m m^T / V,   R_p -= S p / mu,   K_pp -= S / mu.
using ProjectionMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 8, 8>;

// S of a simplex of dimension d and volume V, where the P1 integrals are exact:
// int N_a N_b = V (1 + delta_ab) / ((d + 1)(d + 2)), int N_a = V / (d + 1).
inline void simplex_projection(double volume, int dim, int np, ProjectionMatrix& S) {
  const double d1 = dim + 1.0, mass = volume / (d1 * (dim + 2.0)), mean = volume / (d1 * d1);
  S = Eigen::MatrixXd::Constant(np, np, mass - mean);  // bounded: on the stack, no allocation per cell
  S.diagonal().array() += mass;
}

// S of any cell from its quadrature sums M and m (Hex8, Quad4: the trilinear N_a N_b det J0).
inline void projection_from_sums(const ProjectionMatrix& M, const Eigen::VectorXd& m, double volume,
                                 ProjectionMatrix& S) {
  S = M - m * m.transpose() / volume;
}

inline void pressure_projection(const ProjectionMatrix& S, double inv_mu, const Eigen::VectorXd& p, bool tangent,
                                SolidCellOutput& out) {
  const int np = static_cast<int>(p.size());
  out.R.tail(np).noalias() -= inv_mu * (S * p);
  if (tangent) out.K.bottomRightCorner(np, np) -= inv_mu * S;
}

}  // namespace poroheart
