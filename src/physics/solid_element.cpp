#include "physics/solid_element.hpp"

#include "models/tissue/ad_tangent.hpp"
#include "physics/darcy_element.hpp"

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

// Strain-displacement matrix of node a, component k: dE_voigt = B(:, k) du_k (Bonet & Wood 9.4).
inline void fill_B(const Mat3& F, const Eigen::Vector3d& g, Eigen::Matrix<double, 6, 3>& B) {
  for (int k = 0; k < 3; ++k) {
    B(0, k) = F(k, 0) * g(0);
    B(1, k) = F(k, 1) * g(1);
    B(2, k) = F(k, 2) * g(2);
    B(3, k) = F(k, 0) * g(1) + F(k, 1) * g(0);
    B(4, k) = F(k, 1) * g(2) + F(k, 2) * g(1);
    B(5, k) = F(k, 0) * g(2) + F(k, 2) * g(0);
  }
}

inline Vec6 to_voigt(const Mat3& S) {
  Vec6 v;
  v << S(0, 0), S(1, 1), S(2, 2), S(0, 1), S(1, 2), S(0, 2);
  return v;
}

// The Lagrange-multiplier stress S_p = -p J C^-1 and its tangent (Holzapfel 2000, eq. 6.166):
//   dS_p/dE = -p J (C^-1 (x) C^-1 - 2 I_{C^-1}),  I_{C^-1}_ijkl = (C^-1_ik C^-1_jl + C^-1_il C^-1_jk)/2,
// which in the Voigt form with engineering-shear columns is D(ij, kl) = dS_p_ij/dE_kl.
// J = det F, Ci = C^-1.
void pressure_stress(double J, const Mat3& Ci, double p, bool tangent, TissueResponse& out) {
  static const int index[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};
  out.S = -p * J * Ci;
  if (!tangent) return;
  for (int I = 0; I < 6; ++I)
    for (int K = 0; K < 6; ++K) {
      const int i = index[I][0], j = index[I][1], k = index[K][0], l = index[K][1];
      out.dS_dE(I, K) = -p * J * (Ci(i, j) * Ci(k, l) - (Ci(i, k) * Ci(j, l) + Ci(i, l) * Ci(j, k)));
    }
}

// The history slice of quadrature point q.
void point_history(const SolidCellInput& in, std::size_t q, TissuePoint& pt) {
  if (in.state_stride == 0 || in.state_n.empty()) return;
  const std::size_t k = q * static_cast<std::size_t>(in.state_stride), n = static_cast<std::size_t>(in.state_stride);
  pt.state_n = in.state_n.subspan(k, n);
  pt.state = in.state.subspan(k, n);
}

// Linear simplices map affinely onto the reference cell: their shape-function gradients, and so
// F and J, are the same at every quadrature point.
bool affine(CellType t) { return t == CellType::Tet4 || t == CellType::Tri3 || t == CellType::Line2; }

Mat3 skew(const Eigen::Vector3d& a) {
  Mat3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

}  // namespace

void solid_cell(const SolidCellInput& in, bool want_tangent, SolidCellOutput& out) {
  const Tabulation& tab = *in.u_space;
  const int n = static_cast<int>(in.X.rows());
  const int nc = in.ncomp;
  const bool has_p = in.p_space != nullptr;
  const bool poro = in.perfusion != nullptr;  // pore pressure; else the incompressibility multiplier
  const int np = has_p ? static_cast<int>(in.p.size()) : 0;
  const int ndof = n * nc + np;
  out.R.setZero(ndof);
  if (want_tangent) out.K.setZero(ndof, ndof);
  out.min_J = 1e300;
  out.porosity_ok = true;
  MassBalancePoint mb;
  Mat3 jac_inv;

  GradientMatrix grad;
  // Bounded sizes keep these on the stack and let Eigen use small-matrix products.
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 3 * kMaxNodes> B(6, n * nc), DB(6, n * nc);
  Eigen::Matrix<double, 6, 3> Ba;
  TissuePoint pt;
  pt.t = in.t;
  pt.dt = in.dt;
  pt.tangent = want_tangent;
  pt.energy = false;
  TissueResponse resp, presp;

  const bool constant_geometry = affine(in.type);
  double detJ0 = 0.0, J = 1.0, J_n = 1.0;
  Mat3 F, Ci;
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    if (q == 0 || !constant_geometry) {
      reference_gradients(tab.dN[q], in.X, grad, detJ0, &jac_inv);
      F = Mat3::Identity() + in.u.transpose() * grad;
      J = F.determinant();
      if (has_p) Ci = (F.transpose() * F).inverse();
      for (int a = 0; a < n; ++a) {
        fill_B(F, grad.row(a).transpose(), Ba);
        B.middleCols(a * nc, nc) = Ba.leftCols(nc);
      }
      if (poro) {
        pressure_gradients(in.p_space->dN[q], jac_inv, mb.G);
        J_n = (Mat3::Identity() + in.u_n.transpose() * grad).determinant();
        mb.grad_p = mb.G.transpose() * in.p;
        mb.grad_p_n = mb.G.transpose() * in.p_n;
      }
    }
    const double w = tab.rule->weights[q] * detJ0;
    out.min_J = std::min(out.min_J, J);
    if (!(J > 0.0)) continue;  // reported through min_J; the caller rejects the state

    pt.F = F;
    pt.frame = frame_of(in, q);
    pt.Ta = tension_of(in, q);
    point_history(in, q, pt);
    in.material->evaluate(pt, has_p && !poro, resp);  // the mixed formulation replaces volumetric parts
    double pq = 0.0;
    if (has_p) {
      pq = in.p.dot(in.p_space->N[q]);
      pressure_stress(J, Ci, pq, want_tangent, presp);
      resp.S += presp.S;
      if (want_tangent) resp.dS_dE += presp.dS_dE;
    }
    const Vec6 Sv = to_voigt(resp.S);
    out.R.head(n * nc).noalias() += w * (B.transpose() * Sv);

    // J C^-1 couples pressure and displacement in the tangent.
    DofVector BtJ;  // dJ/du
    if (has_p && want_tangent) {
      const Vec6 JCinv = J * to_voigt(Ci);
      BtJ.noalias() = B.transpose() * JCinv;
    }
    if (poro) {
      mb.w = w;
      mb.frame = &pt.frame;
      mb.N = &in.p_space->N[q];
      mb.J = J;
      mb.J_n = J_n;
      mb.p = pq;
      mb.p_n = in.p_n.dot(*mb.N);
      if (!mass_balance_point(in, mb, want_tangent ? &BtJ : nullptr, out)) out.porosity_ok = false;
    } else if (has_p) {
      out.R.tail(np) -= w * (J - 1.0) * in.p_space->N[q];
    }
    if (!want_tangent) continue;

    DB.noalias() = resp.dS_dE * B;
    out.K.topLeftCorner(n * nc, n * nc).noalias() += w * B.transpose().lazyProduct(DB);
    // Geometric stiffness: (grad N_a . S grad N_b) I.
    const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxNodes, 3> gS = grad * resp.S;
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxNodes, kMaxNodes> GS =
        gS.lazyProduct(grad.transpose());
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int k = 0; k < nc; ++k) out.K(a * nc + k, b * nc + k) += w * GS(a, b);
    if (has_p) {
      const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 3 * kMaxNodes, kMaxNodes> Kup =
          -w * BtJ * in.p_space->N[q].transpose();
      out.K.topRightCorner(n * nc, np) += Kup;
      if (!poro) out.K.bottomLeftCorner(np, n * nc) += Kup.transpose();  // d(J - 1)/du
    }
  }
}

void mass_cell(const SolidCellInput& in, double density, ElementMatrix& M) {
  const Tabulation& tab = *in.u_space;
  const int n = static_cast<int>(in.X.rows()), nc = in.ncomp;
  M.setZero(n * nc, n * nc);
  GradientMatrix grad;
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    double detJ0 = 0.0;
    reference_gradients(tab.dN[q], in.X, grad, detJ0);
    const double w = density * tab.rule->weights[q] * detJ0;
    const Eigen::VectorXd& N = tab.N[q];
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int k = 0; k < nc; ++k) M(a * nc + k, b * nc + k) += w * N(a) * N(b);
  }
}

void solid_cell_stress(const SolidCellInput& in, Mat3& sigma, double& J_avg, double* energy) {
  const Tabulation& tab = *in.u_space;
  const bool has_p = in.p_space != nullptr;
  GradientMatrix grad;
  TissuePoint pt;
  pt.t = in.t;
  pt.dt = in.dt;
  pt.tangent = false;
  pt.energy = energy != nullptr;
  TissueResponse resp;
  sigma.setZero();
  J_avg = 0.0;
  if (energy) *energy = 0.0;
  double volume = 0.0;
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    double detJ0 = 0.0;
    reference_gradients(tab.dN[q], in.X, grad, detJ0);
    const double w = tab.rule->weights[q] * detJ0;
    const Mat3 F = Mat3::Identity() + in.u.transpose() * grad;
    const double J = F.determinant();
    pt.F = F;
    pt.frame = frame_of(in, q);
    pt.Ta = tension_of(in, q);
    point_history(in, q, pt);
    in.material->evaluate(pt, has_p && !in.perfusion, resp);
    Mat3 S = resp.S;
    if (has_p) S -= in.p.dot(in.p_space->N[q]) * J * (F.transpose() * F).inverse();
    sigma += w * (F * S * F.transpose()) / J;
    J_avg += w * J;
    if (energy) *energy += w * resp.psi;
    volume += w;
  }
  sigma /= volume;
  J_avg /= volume;
}

void perfusion_cell_fields(const SolidCellInput& in, PerfusionCellFields& out) {
  const Tabulation& tab = *in.u_space;
  GradientMatrix grad, G;
  Mat3 jac_inv;
  out = PerfusionCellFields{};
  double volume = 0.0, detJ0 = 0.0, J = 1.0;
  Mat3 F;
  Vec3 grad_p = Vec3::Zero();
  const bool constant_geometry = affine(in.type);
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    if (q == 0 || !constant_geometry) {
      reference_gradients(tab.dN[q], in.X, grad, detJ0, &jac_inv);
      F = Mat3::Identity() + in.u.transpose() * grad;
      J = F.determinant();
      pressure_gradients(in.p_space->dN[q], jac_inv, G);
      grad_p = G.transpose() * in.p;
    }
    const double w = tab.rule->weights[q] * detJ0;
    Porosity phi;
    if (!in.perfusion->porosity->evaluate(J, in.p.dot(in.p_space->N[q]), phi)) phi.phi = 0.0;
    Permeability k;
    in.perfusion->permeability->evaluate(phi.phi, frame_of(in, q), k);
    const Vec3 Q = -(k.K * grad_p) / in.perfusion->viscosity;
    out.porosity += w * phi.phi;
    out.fluid_content += w * J * phi.phi;
    out.flux += w * (F * Q) / J;
    volume += w;
  }
  out.content = out.fluid_content;
  out.porosity /= volume;
  out.fluid_content /= volume;
  out.flux /= volume;
}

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

void spring(const FacetInput& in, double k, bool normal_only, bool want_tangent, SolidCellOutput& out) {
  const Tabulation& tab = *in.space;
  const int n = static_cast<int>(in.X.rows()), nc = in.ncomp;
  const bool line = cell_dimension(in.type) == 1;
  out.R.setZero(n * nc);
  if (want_tangent) out.K.setZero(n * nc, n * nc);
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    double dA;
    Eigen::Vector3d N0;
    reference_measure(in, q, line, dA, N0);
    const Mat3 P = normal_only ? Mat3(N0 * N0.transpose()) : Mat3::Identity();
    const Eigen::VectorXd& N = tab.N[q];
    const Eigen::Vector3d uq = in.u.transpose() * N;
    const double w = tab.rule->weights[q] * dA * k;
    for (int a = 0; a < n; ++a) out.R.segment(a * nc, nc) += (w * N(a)) * (P * uq).head(nc);
    if (!want_tangent) continue;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) out.K.block(a * nc, b * nc, nc, nc) += (w * N(a) * N(b)) * P.topLeftCorner(nc, nc);
  }
}

}  // namespace poroheart
