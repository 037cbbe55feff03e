#include "physics/facet_terms.hpp"

namespace poroheart {

namespace {

Mat3 skew(const Eigen::Vector3d& a) {
  Mat3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

}  // namespace

namespace {
// Surface tangents a1 = dx/dxi, a2 = dx/deta of a facet at a point (3D facets), or a1 for lines.
void facet_tangents(const Eigen::MatrixXd& dN, const NodeMatrix& x, Eigen::Vector3d& a1, Eigen::Vector3d& a2) {
  a1 = x.transpose() * dN.col(0);
  a2 = dN.cols() > 1 ? Eigen::Vector3d(x.transpose() * dN.col(1)) : Eigen::Vector3d::UnitZ();
}

// Area-weighted outward normal n da / (dxi deta): a1 x a2 (3D), (a1_y, -a1_x) per unit thickness (2D).
Eigen::Vector3d area_normal(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2, bool line) {
  return line ? Eigen::Vector3d(a1.y(), -a1.x(), 0.0) : Eigen::Vector3d(a1.cross(a2));
}
}  // namespace

Eigen::Vector3d facet_area_normal(const Eigen::MatrixXd& dN, const NodeMatrix& X) {
  Eigen::Vector3d a1, a2;
  facet_tangents(dN, X, a1, a2);
  return area_normal(a1, a2, dN.cols() == 1);
}

void follower_pressure(const FacetInput& in, double p, bool want_tangent, SolidCellOutput& out) {
  const Tabulation& tab = *in.space;
  const int n = static_cast<int>(in.X.rows()), nc = in.ncomp;
  const bool line = cell_dimension(in.type) == 1;
  out.R.setZero(n * nc);
  if (want_tangent) out.K.setZero(n * nc, n * nc);
  const NodeMatrix x = in.X + in.u;
  Mat3 rot90 = Mat3::Zero();  // d(n)/d(a1) for lines
  rot90(0, 1) = 1.0;
  rot90(1, 0) = -1.0;
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    const double w = tab.rule->weights[q];
    Eigen::Vector3d a1, a2;
    facet_tangents(tab.dN[q], x, a1, a2);
    const Eigen::Vector3d nda = area_normal(a1, a2, line);
    const Eigen::VectorXd& N = tab.N[q];
    for (int a = 0; a < n; ++a) out.R.segment(a * nc, nc) += (w * p * N(a)) * nda.head(nc);
    if (!want_tangent) continue;
    // d(a1 x a2) = dN_b,xi (-skew(a2)) du_b + dN_b,eta skew(a1) du_b
    for (int b = 0; b < n; ++b) {
      const Mat3 dn = line ? Mat3(tab.dN[q](b, 0) * rot90)
                           : Mat3(tab.dN[q](b, 1) * skew(a1) - tab.dN[q](b, 0) * skew(a2));
      for (int a = 0; a < n; ++a)
        out.K.block(a * nc, b * nc, nc, nc) += (w * p * N(a)) * dn.topLeftCorner(nc, nc);
    }
  }
}

namespace {
// Reference area element and unit normal at a quadrature point.
void reference_measure(const FacetInput& in, std::size_t q, bool line, double& dA, Eigen::Vector3d& normal) {
  Eigen::Vector3d A1, A2;
  facet_tangents(in.space->dN[q], in.X, A1, A2);
  const Eigen::Vector3d nA = area_normal(A1, A2, line);
  dA = nA.norm();
  normal = nA / dA;
}
}  // namespace

void dead_traction(const FacetInput& in, const Vec3& t0, bool want_tangent, SolidCellOutput& out) {
  const Tabulation& tab = *in.space;
  const int n = static_cast<int>(in.X.rows()), nc = in.ncomp;
  const bool line = cell_dimension(in.type) == 1;
  out.R.setZero(n * nc);
  if (want_tangent) out.K.setZero(n * nc, n * nc);
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    double dA;
    Eigen::Vector3d N0;
    reference_measure(in, q, line, dA, N0);
    for (int a = 0; a < n; ++a) out.R.segment(a * nc, nc) -= (tab.rule->weights[q] * dA * tab.N[q](a)) * t0.head(nc);
  }
}

void spring(const FacetInput& in, double k, SpringDirection direction, bool want_tangent, SolidCellOutput& out) {
  const Tabulation& tab = *in.space;
  const int n = static_cast<int>(in.X.rows()), nc = in.ncomp;
  const bool line = cell_dimension(in.type) == 1;
  out.R.setZero(n * nc);
  if (want_tangent) out.K.setZero(n * nc, n * nc);
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    double dA;
    Eigen::Vector3d N0;
    reference_measure(in, q, line, dA, N0);
    const Mat3 NN = N0 * N0.transpose();
    const Mat3 P = direction == SpringDirection::All      ? Mat3::Identity()
                   : direction == SpringDirection::Normal ? NN
                                                          : Mat3(Mat3::Identity() - NN);
    const Eigen::VectorXd& N = tab.N[q];
    const Eigen::Vector3d uq = in.u.transpose() * N;
    const double w = tab.rule->weights[q] * dA * k;
    for (int a = 0; a < n; ++a) out.R.segment(a * nc, nc) += (w * N(a)) * (P * uq).head(nc);
    if (!want_tangent) continue;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) out.K.block(a * nc, b * nc, nc, nc) += (w * N(a) * N(b)) * P.topLeftCorner(nc, nc);
  }
}

void fluid_inflow(const FacetInput& in, double qbar_dt, bool want_tangent, SolidCellOutput& out) {
  const Tabulation& tab = *in.space;
  const int n = static_cast<int>(in.X.rows());
  const bool line = cell_dimension(in.type) == 1;
  out.R.setZero(n);
  if (want_tangent) out.K.setZero(n, n);
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    const Eigen::Vector3d A1 = in.X.transpose() * tab.dN[q].col(0);
    const Eigen::Vector3d A2 = line ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(in.X.transpose() * tab.dN[q].col(1));
    const double dA = A1.cross(A2).norm();
    out.R += (tab.rule->weights[q] * dA * qbar_dt) * tab.N[q];
  }
}

}  // namespace poroheart
