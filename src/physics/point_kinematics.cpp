#include "physics/point_kinematics.hpp"

namespace poroheart {

void reference_gradients(const Eigen::MatrixXd& dN, const NodeMatrix& X, GradientMatrix& grad, double& detJ,
                         Mat3* jac_inv) {
  const int dim = static_cast<int>(dN.cols());
  Mat3 jac = Mat3::Identity();
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j) jac(i, j) = X.col(i).dot(dN.col(j));
  detJ = jac.determinant();
  const Mat3 inv = jac.inverse();
  grad.resize(dN.rows(), 3);
  grad.setZero();
  grad.leftCols(dim).noalias() = dN * inv.topLeftCorner(dim, dim);
  if (jac_inv) *jac_inv = inv;
}

void pressure_gradients(const Eigen::MatrixXd& dN, const Mat3& jac_inv, GradientMatrix& grad) {
  const int dim = static_cast<int>(dN.cols());
  grad.setZero(dN.rows(), 3);
  grad.leftCols(dim).noalias() = dN * jac_inv.topLeftCorner(dim, dim);
}

namespace {

// The columns of node a's components in B: dE_voigt = B(:, k) du_k (Bonet & Wood 9.4).
void fill_B(const Mat3& F, const Eigen::Vector3d& g, Eigen::Matrix<double, 6, 3>& B) {
  for (int k = 0; k < 3; ++k) {
    B(0, k) = F(k, 0) * g(0);
    B(1, k) = F(k, 1) * g(1);
    B(2, k) = F(k, 2) * g(2);
    B(3, k) = F(k, 0) * g(1) + F(k, 1) * g(0);
    B(4, k) = F(k, 1) * g(2) + F(k, 2) * g(1);
    B(5, k) = F(k, 0) * g(2) + F(k, 2) * g(0);
  }
}

}  // namespace

void point_kinematics(const Tabulation& tab, std::size_t q, const NodeMatrix& X, const NodeMatrix& u, int ncomp,
                      KinematicsNeeds needs, PointKinematics& k) {
  reference_gradients(tab.dN[q], X, k.grad, k.detJ0, &k.jac_inv);
  k.F = Mat3::Identity() + u.transpose() * k.grad;
  k.J = k.F.determinant();
  if (needs.inverse_C) k.C_inv = (k.F.transpose() * k.F).inverse();
  if (!needs.strain_matrix) return;
  const int n = static_cast<int>(X.rows());
  k.B.resize(6, n * ncomp);
  Eigen::Matrix<double, 6, 3> Ba;
  for (int a = 0; a < n; ++a) {
    fill_B(k.F, k.grad.row(a).transpose(), Ba);
    k.B.middleCols(a * ncomp, ncomp) = Ba.leftCols(ncomp);
  }
}

bool affine(CellType t) { return t == CellType::Tet4 || t == CellType::Tri3 || t == CellType::Line2; }

}  // namespace poroheart
