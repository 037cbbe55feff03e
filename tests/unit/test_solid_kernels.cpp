// Element kernels of the total-Lagrangian solid (physics/solid_element): the returned tangent K is
// compared with central finite differences of the returned residual R with respect to every
// element dof (displacements and, for the mixed cell, corner pressures), and the residuals are
// checked against exact properties (stress-free reference, rigid motions, balance of internal
// forces and moments, closed-surface identities of the follower pressure, total loads).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "models/registries.hpp"
#include "fem/reference_element.hpp"
#include "mesh/mesh.hpp"
#include "physics/material.hpp"
#include "physics/facet_terms.hpp"
#include "physics/solid_element.hpp"
#include "output/cell_fields.hpp"

#include "builtin_registries.hpp"

using namespace poroheart;

namespace {

using poroheart::testing::builtin;

Material make_material(const std::vector<std::string>& names, const FiberFrame& frame = {}) {
  Material m;
  m.region = "test";
  for (const auto& n : names) {
    m.parts.emplace_back(builtin().tissue.create_default(n), n);
  }
  m.frame = frame;
  return m;
}

FiberFrame random_frame(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Mat3 A;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A(i, j) = g(rng);
  Eigen::HouseholderQR<Mat3> qr(A);
  const Mat3 Q = qr.householderQ();
  FiberFrame fr;
  fr.f = Q.col(0);
  fr.s = Q.col(1);
  fr.n = fr.f.cross(fr.s);
  return fr;
}

Mat3 random_rotation(std::mt19937& rng) {
  const FiberFrame fr = random_frame(rng);
  Mat3 Q;
  Q << fr.f, fr.s, fr.n;
  return Q;
}

// Reference nodes of `type` under a random affine map of the first `dim` coordinates (det > 0,
// near a similarity of size `size`), every node moved by up to `jitter` * size (curved cells).
NodeMatrix random_geometry(CellType type, int dim, double size, double jitter, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto ref = reference_nodes(type);
  Mat3 A = Mat3::Identity();
  for (;;) {
    A.setIdentity();
    for (int i = 0; i < dim; ++i)
      for (int j = 0; j < dim; ++j) A(i, j) += 0.25 * u(rng);
    if (A.topLeftCorner(dim, dim).determinant() > 0.5) break;
  }
  Vec3 offset(u(rng), u(rng), u(rng));
  NodeMatrix X(static_cast<Eigen::Index>(ref.size()), 3);
  for (std::size_t a = 0; a < ref.size(); ++a) {
    Vec3 x = size * (A * ref[a] + offset);
    for (int i = 0; i < dim; ++i) x(i) += jitter * size * u(rng);
    if (dim < 3) x.tail(3 - dim).setZero();
    X.row(static_cast<Eigen::Index>(a)) = x.transpose();
  }
  return X;
}

// A facet embedded in 3D: the reference facet mapped by a random 3x3 map, plus out-of-plane jitter.
NodeMatrix random_facet_3d(CellType type, double jitter, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto ref = reference_nodes(type);
  Mat3 A;
  for (;;) {
    A = Mat3::Identity();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A(i, j) += 0.4 * u(rng);
    if (A.determinant() > 0.5) break;
  }
  NodeMatrix X(static_cast<Eigen::Index>(ref.size()), 3);
  for (std::size_t a = 0; a < ref.size(); ++a)
    X.row(static_cast<Eigen::Index>(a)) = (A * ref[a] + jitter * Vec3(u(rng), u(rng), u(rng))).transpose();
  return X;
}

NodeMatrix random_displacement(Eigen::Index n, int ncomp, double amplitude, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  NodeMatrix U = NodeMatrix::Zero(n, 3);
  for (Eigen::Index a = 0; a < n; ++a)
    for (int k = 0; k < ncomp; ++k) U(a, k) = amplitude * u(rng);
  return U;
}

// A smooth moderate displacement (affine + quadratic field, plus a little nodal noise), so that
// quadratic cells do not fold: |grad u| stays around 0.1-0.15.
NodeMatrix smooth_displacement(const NodeMatrix& X, int ncomp, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 lo = X.colwise().minCoeff().transpose(), hi = X.colwise().maxCoeff().transpose();
  const double size = (hi - lo).norm();
  Mat3 G;
  std::array<Mat3, 3> H;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      G(i, j) = 0.1 * u(rng);
      for (int k = 0; k < 3; ++k) H[static_cast<std::size_t>(i)](j, k) = 0.05 * u(rng) / size;
    }
  const Vec3 c(u(rng), u(rng), u(rng));
  NodeMatrix U = NodeMatrix::Zero(X.rows(), 3);
  for (Eigen::Index a = 0; a < X.rows(); ++a) {
    const Vec3 Y = X.row(a).transpose() - lo;
    for (int i = 0; i < ncomp; ++i)
      U(a, i) = 0.1 * size * c(i) + G.row(i).dot(Y) + Y.dot(H[static_cast<std::size_t>(i)] * Y) + 0.005 * size * u(rng);
  }
  return U;
}

Eigen::VectorXd flatten(const NodeMatrix& u, int ncomp) {
  Eigen::VectorXd x(u.rows() * ncomp);
  for (Eigen::Index a = 0; a < u.rows(); ++a)
    for (int k = 0; k < ncomp; ++k) x(a * ncomp + k) = u(a, k);
  return x;
}

NodeMatrix unflatten(const Eigen::VectorXd& x, Eigen::Index n, int ncomp) {
  NodeMatrix u = NodeMatrix::Zero(n, 3);
  for (Eigen::Index a = 0; a < n; ++a)
    for (int k = 0; k < ncomp; ++k) u(a, k) = x(a * ncomp + k);
  return u;
}

using ResidualFn = std::function<ElementVector(const Eigen::VectorXd&)>;

Eigen::MatrixXd fd_jacobian(const ResidualFn& f, const Eigen::VectorXd& x0, double h) {
  Eigen::VectorXd x = x0;
  const ElementVector r0 = f(x0);
  Eigen::MatrixXd J(r0.size(), x0.size());
  for (Eigen::Index j = 0; j < x0.size(); ++j) {
    x(j) = x0(j) + h;
    const ElementVector rp = f(x);
    x(j) = x0(j) - h;
    const ElementVector rm = f(x);
    x(j) = x0(j);
    J.col(j) = (rp - rm) / (2.0 * h);
  }
  return J;
}

// ---- Cells ---------------------------------------------------------------------------------

struct CellCase {
  std::string name;
  SolidCellInput in;
  Material material;
};

// Dofs [u (node-major), p] <-> SolidCellInput.
Eigen::VectorXd cell_dofs(const SolidCellInput& in) {
  Eigen::VectorXd x(in.u.rows() * in.ncomp + in.p.size());
  x << flatten(in.u, in.ncomp), in.p;
  return x;
}

SolidCellOutput run_cell(SolidCellInput in, const Eigen::VectorXd& x, bool tangent,
                         const DarcyCellInput* darcy = nullptr) {
  const Eigen::Index n = in.X.rows(), nu = n * in.ncomp;
  in.u = unflatten(x.head(nu), n, in.ncomp);
  in.p = x.tail(x.size() - nu);
  SolidCellOutput out;
  solid_cell(in, darcy, tangent, out);
  return out;
}

// The cases of the brief plus a 2D (plane strain) cell. `material` must outlive the input: the
// input's pointer is set by the caller after the CellCase is in place.
std::vector<CellCase> cell_cases(std::mt19937& rng) {
  std::vector<CellCase> cases;
  {
    CellCase c;
    c.name = "Tet4 displacement, neo_hooke";
    c.material = make_material({"neo_hooke"});
    c.in.type = CellType::Tet4;
    c.in.u_space = &tabulate(CellType::Tet4, 2);
    c.in.X = random_geometry(CellType::Tet4, 3, 1.0, 0.05, rng);
    cases.push_back(std::move(c));
  }
  {
    CellCase c;
    c.name = "Tet10 mixed, guccione_isochoric";
    c.material = make_material({"guccione_isochoric"}, random_frame(rng));
    c.in.type = CellType::Tet10;
    c.in.u_space = &tabulate(CellType::Tet10, 4);
    c.in.p_space = &tabulate(CellType::Tet4, 4);
    c.in.X = random_geometry(CellType::Tet10, 3, 1.0, 0.03, rng);
    c.in.p = Eigen::Vector4d::Random();  // kPa
    cases.push_back(std::move(c));
  }
  {
    CellCase c;
    c.name = "Hex8 displacement, guccione_isochoric + volumetric_st91";
    c.material = make_material({"guccione_isochoric", "volumetric_st91"}, random_frame(rng));
    c.in.type = CellType::Hex8;
    c.in.u_space = &tabulate(CellType::Hex8, 3);
    c.in.X = random_geometry(CellType::Hex8, 3, 0.5, 0.05, rng);
    cases.push_back(std::move(c));
  }
  {
    CellCase c;
    c.name = "Quad4 2D displacement, neo_hooke";
    c.material = make_material({"neo_hooke"});
    c.in.type = CellType::Quad4;
    c.in.ncomp = 2;
    c.in.u_space = &tabulate(CellType::Quad4, 3);
    c.in.X = random_geometry(CellType::Quad4, 2, 0.5, 0.05, rng);
    cases.push_back(std::move(c));
  }
  for (auto& c : cases) c.in.u = smooth_displacement(c.in.X, c.in.ncomp, rng);
  return cases;
}

}  // namespace

TEST(SolidKernels, CellTangentMatchesFiniteDifferences) {
  std::mt19937 rng(2024);
  auto cases = cell_cases(rng);
  for (auto& c : cases) {
    SCOPED_TRACE(c.name);
    c.in.material = &c.material;
    if (c.in.p_space) {
      ASSERT_EQ(c.in.p_space->rule->weights.size(), c.in.u_space->rule->weights.size());
    }
    const Eigen::VectorXd x0 = cell_dofs(c.in);
    const SolidCellOutput out = run_cell(c.in, x0, true);
    ASSERT_GT(out.min_J, 0.7);
    ASSERT_LT(out.min_J, 1.5);
    ASSERT_EQ(out.R.size(), x0.size());
    ASSERT_EQ(out.K.rows(), x0.size());
    ASSERT_EQ(out.K.cols(), x0.size());
    const Eigen::MatrixXd Kfd = fd_jacobian([&](const Eigen::VectorXd& x) { return run_cell(c.in, x, false).R; },
                                            x0, 1e-6);
    ASSERT_GT(out.K.norm(), 0.0);
    EXPECT_LT((out.K - Kfd).norm() / out.K.norm(), 1e-6);
    // A hyperelastic cell (and the Lagrange-multiplier term) has a symmetric tangent.
    EXPECT_LT((out.K - out.K.transpose()).norm() / out.K.norm(), 1e-10);
    if (c.in.p_space) {
      // The pressure block: R_p = -int q (J - 1) does not depend on p.
      const Eigen::Index np = c.in.p.size();
      EXPECT_EQ(out.K.bottomRightCorner(np, np).norm(), 0.0);
      EXPECT_GT(out.K.topRightCorner(out.K.rows() - np, np).norm(), 0.0);
    }
  }
}

TEST(SolidKernels, ZeroStateHasZeroResidual) {
  std::mt19937 rng(5);
  auto cases = cell_cases(rng);
  for (auto& c : cases) {
    SCOPED_TRACE(c.name);
    c.in.material = &c.material;
    c.in.u.setZero();
    c.in.p.setZero();
    SolidCellOutput out;
    solid_cell(c.in, nullptr, true, out);
    EXPECT_LT(out.R.norm(), 1e-14) << out.R.transpose();
    EXPECT_NEAR(out.min_J, 1.0, 1e-14);
    EXPECT_GT(out.K.norm(), 0.0);  // the reference state is not tangent-free
  }
}

TEST(SolidKernels, RigidMotionHasZeroResidual) {
  std::mt19937 rng(17);
  auto cases = cell_cases(rng);
  for (auto& c : cases) {
    SCOPED_TRACE(c.name);
    c.in.material = &c.material;
    c.in.p.setZero();
    const Vec3 t = Vec3::Random();
    // Translation.
    c.in.u = NodeMatrix::Zero(c.in.X.rows(), 3);
    for (Eigen::Index a = 0; a < c.in.X.rows(); ++a) c.in.u.row(a).head(c.in.ncomp) = t.head(c.in.ncomp).transpose();
    SolidCellOutput out;
    solid_cell(c.in, nullptr, false, out);
    EXPECT_LT(out.R.norm(), 1e-13) << out.R.transpose();
    // Finite rotation (about z in 2D): u = (Q - I) X + t.
    Mat3 Q = random_rotation(rng);
    if (c.in.ncomp == 2) Q = Eigen::AngleAxisd(0.9, Vec3::UnitZ()).toRotationMatrix();
    for (Eigen::Index a = 0; a < c.in.X.rows(); ++a) {
      const Vec3 X = c.in.X.row(a).transpose();
      c.in.u.row(a) = ((Q - Mat3::Identity()) * X + t).transpose();
      if (c.in.ncomp == 2) c.in.u(a, 2) = 0.0;
    }
    solid_cell(c.in, nullptr, false, out);
    EXPECT_NEAR(out.min_J, 1.0, 1e-12);
    EXPECT_LT(out.R.norm(), 1e-11) << out.R.transpose();
    // A deformation that is not rigid is not stress free (the check above can fail).
    c.in.u.col(0) += 0.05 * c.in.X.col(0);
    solid_cell(c.in, nullptr, false, out);
    EXPECT_GT(out.R.norm(), 1e-4);
  }
}

// Internal forces of any state balance: sum_a f_a = 0 (partition of unity) and
// sum_a x_a x f_a = 0 (the Cauchy stress F S F^T / J is symmetric).
TEST(SolidKernels, InternalForcesAndMomentsBalance) {
  std::mt19937 rng(71);
  auto cases = cell_cases(rng);
  for (auto& c : cases) {
    SCOPED_TRACE(c.name);
    c.in.material = &c.material;
    SolidCellOutput out;
    solid_cell(c.in, nullptr, false, out);
    const int nc = c.in.ncomp;
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    double scale = 0.0;
    for (Eigen::Index a = 0; a < c.in.X.rows(); ++a) {
      Vec3 f = Vec3::Zero();
      f.head(nc) = out.R.segment(a * nc, nc);
      const Vec3 x = (c.in.X.row(a) + c.in.u.row(a)).transpose();
      force += f;
      moment += x.cross(f);
      scale += f.norm() * x.norm();
    }
    ASSERT_GT(scale, 1e-6);
    EXPECT_LT(force.norm(), 1e-12 * scale) << force.transpose();
    EXPECT_LT(moment.norm(), 1e-12 * scale) << moment.transpose();
  }
}

// Under the mixed formulation volumetric parts are dropped (the multiplier enforces J = 1).
TEST(SolidKernels, MixedFormulationSkipsVolumetricParts) {
  std::mt19937 rng(3);
  auto cases = cell_cases(rng);
  CellCase& c = cases[1];
  ASSERT_TRUE(c.in.p_space != nullptr);
  Material with_vol = c.material;
  with_vol.parts.emplace_back(builtin().tissue.create_default("volumetric_st91"), "volumetric_st91");
  SolidCellOutput a, b;
  c.in.material = &c.material;
  solid_cell(c.in, nullptr, true, a);
  c.in.material = &with_vol;
  solid_cell(c.in, nullptr, true, b);
  EXPECT_LT((a.R - b.R).norm(), 1e-14 * a.R.norm());
  EXPECT_LT((a.K - b.K).norm(), 1e-14 * a.K.norm());
  // Without the pressure space the same part does contribute.
  SolidCellInput disp = c.in;
  disp.p_space = nullptr;
  disp.p.resize(0);
  SolidCellOutput d1, d2;
  disp.material = &c.material;
  solid_cell(disp, nullptr, false, d1);
  disp.material = &with_vol;
  solid_cell(disp, nullptr, false, d2);
  EXPECT_GT((d1.R - d2.R).norm(), 1e-3 * d1.R.norm());
}

// Mixed cell at u = 0 with a uniform pressure p0: S_total = -p0 I, so R_u,a = -p0 int grad N_a dV
// (computed here independently from the tabulation) and R_p = -int q (J - 1) = 0.
TEST(SolidKernels, MixedUniformPressureAtReference) {
  std::mt19937 rng(9);
  auto cases = cell_cases(rng);
  CellCase& c = cases[1];
  c.in.material = &c.material;
  c.in.u.setZero();
  const double p0 = 1.3;
  c.in.p.setConstant(p0);
  SolidCellOutput out;
  solid_cell(c.in, nullptr, false, out);
  const Eigen::Index nu = c.in.X.rows() * 3;
  EXPECT_LT(out.R.tail(4).norm(), 1e-14);
  // Expected R_u = -p0 int grad N_a dV, computed independently from the tabulation.
  const Tabulation& tab = *c.in.u_space;
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(nu);
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    const Mat3 jac = c.in.X.transpose() * tab.dN[q];  // dX/dxi
    const Eigen::MatrixXd grad = tab.dN[q] * jac.inverse();
    const double w = tab.rule->weights[q] * jac.determinant();
    for (Eigen::Index a = 0; a < c.in.X.rows(); ++a) expected.segment<3>(a * 3) -= w * p0 * grad.row(a).transpose();
  }
  ASSERT_GT(expected.norm(), 1e-3);
  EXPECT_LT((out.R.head(nu) - expected).norm(), 1e-12 * expected.norm());
}

// ---- Facets --------------------------------------------------------------------------------

namespace {

struct FacetCase {
  std::string name;
  FacetInput in;
};

std::vector<FacetCase> facet_cases(std::mt19937& rng) {
  std::vector<FacetCase> cases;
  auto add3d = [&](const std::string& name, CellType t, int degree, double jitter) {
    FacetCase c;
    c.name = name;
    c.in.type = t;
    c.in.ncomp = 3;
    c.in.space = &tabulate(t, degree);
    c.in.X = random_facet_3d(t, jitter, rng);
    c.in.u = random_displacement(c.in.X.rows(), 3, 0.08, rng);
    cases.push_back(std::move(c));
  };
  auto add2d = [&](const std::string& name, CellType t, int degree) {
    FacetCase c;
    c.name = name;
    c.in.type = t;
    c.in.ncomp = 2;
    c.in.space = &tabulate(t, degree);
    c.in.X = random_geometry(t, 2, 1.0, 0.05, rng);
    c.in.u = random_displacement(c.in.X.rows(), 2, 0.08, rng);
    cases.push_back(std::move(c));
  };
  add3d("Tri3", CellType::Tri3, 2, 0.0);
  add3d("Tri6", CellType::Tri6, 4, 0.1);
  add3d("Quad4", CellType::Quad4, 4, 0.1);
  add2d("Line2 (2D)", CellType::Line2, 2);
  add2d("Line3 (2D)", CellType::Line3, 4);
  return cases;
}

using FacetKernel = std::function<void(const FacetInput&, bool, SolidCellOutput&)>;

void check_facet_tangent(const FacetCase& c, const FacetKernel& kernel, bool expect_nonzero) {
  const Eigen::VectorXd x0 = flatten(c.in.u, c.in.ncomp);
  SolidCellOutput out;
  kernel(c.in, true, out);
  ASSERT_EQ(out.R.size(), x0.size());
  ASSERT_EQ(out.K.rows(), x0.size());
  ASSERT_EQ(out.K.cols(), x0.size());
  const Eigen::MatrixXd Kfd = fd_jacobian(
      [&](const Eigen::VectorXd& x) {
        FacetInput in = c.in;
        in.u = unflatten(x, c.in.X.rows(), c.in.ncomp);
        SolidCellOutput o;
        kernel(in, false, o);
        return o.R;
      },
      x0, 1e-6);
  if (expect_nonzero) {
    ASSERT_GT(out.K.norm(), 0.0);
    EXPECT_LT((out.K - Kfd).norm() / out.K.norm(), 1e-6) << "K =\n" << out.K << "\nFD =\n" << Kfd;
  } else {
    EXPECT_EQ(out.K.norm(), 0.0);
    EXPECT_LT(Kfd.norm(), 1e-9);
  }
}

double reference_length_or_area(const FacetCase& c) {
  // Integrate the reference measure independently: |dX/dxi| (lines) or |dX/dxi x dX/deta|.
  const Tabulation& tab = *c.in.space;
  double A = 0.0;
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    const Vec3 a1 = c.in.X.transpose() * tab.dN[q].col(0);
    const double dA = tab.dN[q].cols() > 1 ? a1.cross(Vec3(c.in.X.transpose() * tab.dN[q].col(1))).norm() : a1.norm();
    A += tab.rule->weights[q] * dA;
  }
  return A;
}

}  // namespace

TEST(SolidKernels, FollowerPressureTangentMatchesFiniteDifferences) {
  std::mt19937 rng(101);
  for (const auto& c : facet_cases(rng)) {
    SCOPED_TRACE(c.name);
    check_facet_tangent(c, [](const FacetInput& in, bool t, SolidCellOutput& o) { follower_pressure(in, 1.7, t, o); },
                        true);
  }
}

TEST(SolidKernels, SpringTangentMatchesFiniteDifferences) {
  std::mt19937 rng(202);
  for (const auto direction : {SpringDirection::All, SpringDirection::Normal, SpringDirection::Tangential}) {
    for (const auto& c : facet_cases(rng)) {
      SCOPED_TRACE(c.name + " direction " + std::to_string(static_cast<int>(direction)));
      check_facet_tangent(
          c, [&](const FacetInput& in, bool t, SolidCellOutput& o) { spring(in, 3.5, direction, t, o); }, true);
    }
  }
}

// A rigid translation along the normal of a flat facet stretches only the normal spring, one in
// its plane only the tangential one; the normal and tangential springs add up to the full one.
TEST(SolidKernels, SpringDirectionsSplitTheDisplacement) {
  FacetInput in;
  in.type = CellType::Tri3;
  in.space = &tabulate(CellType::Tri3, 2);
  in.X.resize(3, 3);
  in.X << 0, 0, 0, 2, 0, 0, 0, 1, 0;  // in z = 0, area 1, normal +z
  in.u.resize(3, 3);
  SolidCellOutput all, normal, tangential;
  auto force = [&](SpringDirection d, const Vec3& u, SolidCellOutput& out) {
    for (int a = 0; a < 3; ++a) in.u.row(a) = u.transpose();
    spring(in, 2.0, d, true, out);
  };
  const Vec3 ez(0, 0, 1), ex(1, 0, 0);
  force(SpringDirection::Normal, ez, normal);
  force(SpringDirection::Tangential, ez, tangential);
  EXPECT_NEAR(normal.R.sum(), 2.0, 1e-14);  // k u A in z
  EXPECT_NEAR(tangential.R.norm(), 0.0, 1e-14);
  force(SpringDirection::Normal, ex, normal);
  force(SpringDirection::Tangential, ex, tangential);
  EXPECT_NEAR(normal.R.norm(), 0.0, 1e-14);
  EXPECT_NEAR(tangential.R.sum(), 2.0, 1e-14);
  force(SpringDirection::All, Vec3(0.3, -0.2, 0.7), all);
  force(SpringDirection::Normal, Vec3(0.3, -0.2, 0.7), normal);
  force(SpringDirection::Tangential, Vec3(0.3, -0.2, 0.7), tangential);
  EXPECT_NEAR((all.R - normal.R - tangential.R).norm(), 0.0, 1e-14);
  EXPECT_NEAR((all.K - normal.K - tangential.K).norm(), 0.0, 1e-13);
}

TEST(SolidKernels, DeadTractionHasNoTangent) {
  std::mt19937 rng(303);
  const Vec3 t0(0.3, -1.2, 0.7);
  for (const auto& c : facet_cases(rng)) {
    SCOPED_TRACE(c.name);
    check_facet_tangent(c, [&](const FacetInput& in, bool t, SolidCellOutput& o) { dead_traction(in, t0, t, o); },
                        false);
  }
}

// Total loads: dead traction sums to -t0 A (reference area); a spring under a uniform
// displacement d sums to k A d (all components) or k A (d.N) N (normal only, flat facets).
TEST(SolidKernels, FacetTotalLoads) {
  std::mt19937 rng(404);
  const Vec3 t0(0.3, -1.2, 0.7), d(0.02, -0.05, 0.04);
  const double k = 3.5;
  for (auto c : facet_cases(rng)) {
    SCOPED_TRACE(c.name);
    const int nc = c.in.ncomp;
    const double A = reference_length_or_area(c);
    ASSERT_GT(A, 0.1);
    auto total = [&](const ElementVector& R) {
      Vec3 s = Vec3::Zero();
      for (Eigen::Index a = 0; a < c.in.X.rows(); ++a) s.head(nc) += R.segment(a * nc, nc);
      return s;
    };
    SolidCellOutput out;
    dead_traction(c.in, t0, false, out);
    Vec3 expected = Vec3::Zero();
    expected.head(nc) = -A * t0.head(nc);
    EXPECT_LT((total(out.R) - expected).norm(), 1e-12) << total(out.R).transpose();

    for (Eigen::Index a = 0; a < c.in.X.rows(); ++a) c.in.u.row(a).head(nc) = d.head(nc).transpose();
    spring(c.in, k, SpringDirection::All, false, out);
    expected.setZero();
    expected.head(nc) = k * A * d.head(nc);
    EXPECT_LT((total(out.R) - expected).norm(), 1e-12);
  }
  // Normal-only spring on a flat Tri3: only the normal part of a uniform displacement counts.
  FacetCase c = facet_cases(rng)[0];
  const Vec3 e1 = (c.in.X.row(1) - c.in.X.row(0)).transpose(), e2 = (c.in.X.row(2) - c.in.X.row(0)).transpose();
  const Vec3 N = e1.cross(e2).normalized();
  const double A = 0.5 * e1.cross(e2).norm();
  for (Eigen::Index a = 0; a < 3; ++a) c.in.u.row(a) = d.transpose();
  SolidCellOutput out;
  spring(c.in, k, SpringDirection::Normal, false, out);
  Vec3 s = Vec3::Zero();
  for (Eigen::Index a = 0; a < 3; ++a) s += out.R.segment<3>(a * 3);
  EXPECT_LT((s - k * A * d.dot(N) * N).norm(), 1e-12);
  // A tangential displacement gives no force.
  const Vec3 tangential = d - d.dot(N) * N;
  for (Eigen::Index a = 0; a < 3; ++a) c.in.u.row(a) = tangential.transpose();
  spring(c.in, k, SpringDirection::Normal, false, out);
  EXPECT_LT(out.R.norm(), 1e-14);
}

namespace {

// Assembles the follower pressure over closed surfaces given as facets of a cell's nodes.
struct ClosedSurface {
  CellType facet;
  int degree;
  std::vector<std::vector<int>> faces;  // outward-oriented facet node lists
};

void assemble_pressure(const ClosedSurface& s, const NodeMatrix& X, const NodeMatrix& u, int nc, double p,
                       ElementVector& R, ElementMatrix& K) {
  const Eigen::Index n = X.rows();
  R.setZero(n * nc);
  K.setZero(n * nc, n * nc);
  for (const auto& face : s.faces) {
    FacetInput in;
    in.type = s.facet;
    in.ncomp = nc;
    in.space = &tabulate(s.facet, s.degree);
    const auto m = static_cast<Eigen::Index>(face.size());
    in.X.resize(m, 3);
    in.u.resize(m, 3);
    for (Eigen::Index a = 0; a < m; ++a) {
      in.X.row(a) = X.row(face[static_cast<std::size_t>(a)]);
      in.u.row(a) = u.row(face[static_cast<std::size_t>(a)]);
    }
    SolidCellOutput out;
    follower_pressure(in, p, true, out);
    for (Eigen::Index a = 0; a < m; ++a)
      for (Eigen::Index b = 0; b < m; ++b)
        K.block(face[static_cast<std::size_t>(a)] * nc, face[static_cast<std::size_t>(b)] * nc, nc, nc) +=
            out.K.block(a * nc, b * nc, nc, nc);
    for (Eigen::Index a = 0; a < m; ++a) R.segment(face[static_cast<std::size_t>(a)] * nc, nc) += out.R.segment(a * nc, nc);
  }
}

// Deformed volume of a cell from its (isoparametric) shape functions.
double deformed_volume(CellType type, const NodeMatrix& x, int degree) {
  const Tabulation& tab = tabulate(type, degree);
  const int dim = cell_dimension(type);
  double V = 0.0;
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    const Eigen::MatrixXd jac = x.leftCols(dim).transpose() * tab.dN[q];
    V += tab.rule->weights[q] * jac.determinant();
  }
  return V;
}

}  // namespace

// On a closed surface int n da = 0 and int x x n da = 0, so the follower-pressure forces have no
// net force or moment; and int x.n da = dim * V, so sum_a x_a . f_a = dim p V (sign and size).
TEST(SolidKernels, FollowerPressureOnClosedSurfaces) {
  std::mt19937 rng(505);
  const double p = 2.3;
  struct Case {
    std::string name;
    CellType cell;
    int dim;
    ClosedSurface surface;
    double jitter;
  };
  const std::vector<Case> cases = {
      {"Tet4 / Tri3", CellType::Tet4, 3, {CellType::Tri3, 2, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}}, 0.0},
      {"Tet10 / Tri6 (curved)",
       CellType::Tet10,
       3,
       {CellType::Tri6, 4, {{0, 2, 1, 6, 5, 4}, {0, 1, 3, 4, 8, 7}, {0, 3, 2, 7, 9, 6}, {1, 2, 3, 5, 9, 8}}},
       0.05},
      {"Hex8 / Quad4", CellType::Hex8, 3,
       {CellType::Quad4, 4, {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}},
       0.0},
      {"Tri3 / Line2 (2D)", CellType::Tri3, 2, {CellType::Line2, 2, {{0, 1}, {1, 2}, {2, 0}}}, 0.0},
      {"Tri6 / Line3 (2D, curved)", CellType::Tri6, 2, {CellType::Line3, 4, {{0, 1, 3}, {1, 2, 4}, {2, 0, 5}}}, 0.05},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const NodeMatrix X = random_geometry(c.cell, c.dim, 1.0, c.jitter, rng);
    const NodeMatrix u = smooth_displacement(X, c.dim, rng);
    const NodeMatrix x = X + u;
    ElementVector R;
    ElementMatrix K;
    assemble_pressure(c.surface, X, u, c.dim, p, R, K);
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    double work = 0.0, scale = 0.0;
    for (Eigen::Index a = 0; a < X.rows(); ++a) {
      Vec3 f = Vec3::Zero();
      f.head(c.dim) = R.segment(a * c.dim, c.dim);
      const Vec3 xa = x.row(a).transpose();
      force += f;
      moment += xa.cross(f);
      work += xa.dot(f);
      scale += f.norm() * (1.0 + xa.norm());
    }
    ASSERT_GT(scale, 0.1);
    EXPECT_LT(force.norm(), 1e-12 * scale) << force.transpose();
    EXPECT_LT(moment.norm(), 1e-12 * scale) << moment.transpose();
    const double V = deformed_volume(c.cell, x, 6);
    ASSERT_GT(V, 0.05);
    EXPECT_NEAR(work, c.dim * p * V, 1e-12 * scale);
    // The net force stays zero under any displacement: its derivative (column sums per
    // component of the assembled tangent) vanishes too.
    for (int k = 0; k < c.dim; ++k) {
      Eigen::RowVectorXd colsum = Eigen::RowVectorXd::Zero(K.cols());
      for (Eigen::Index a = 0; a < X.rows(); ++a) colsum += K.row(a * c.dim + k);
      EXPECT_LT(colsum.norm(), 1e-12 * K.norm());
    }
  }
}

// ---- Poroelastic cells (physics/darcy_element) ---------------------------------------------

namespace {

struct PoroCase {
  std::string name;
  SolidCellInput in;
  Material material;
  Perfusion perfusion;
  DarcyCellInput darcy;
  NodeMatrix u_n;            // the last accepted step's displacement and corner pressures
  Eigen::VectorXd p_n;
  std::vector<PreviousPoint> previous;  // what darcy.previous views
  bool symmetric = false;  // incompressible constituents, constant K: the u/p tangent is symmetric
};

// Points the case's input at its own material and laws, and sets the last accepted step's part of
// the mass balance from its u_n and p_n (call again after changing them).
void prepare(PoroCase& c) {
  c.in.material = &c.material;
  c.darcy.perfusion = &c.perfusion;
  c.previous.assign(c.in.u_space->rule->weights.size(), PreviousPoint{});
  EXPECT_TRUE(previous_points(c.in, c.darcy, c.u_n, c.p_n, c.previous));
  c.darcy.previous = c.previous;
}

Perfusion make_perfusion(const std::string& porosity, const std::string& permeability) {
  Perfusion p;
  p.porosity = builtin().porosity.create_default(porosity);
  p.permeability = builtin().permeability.create_default(permeability);
  p.viscosity = 2.0e-2;
  return p;
}

std::vector<PoroCase> poro_cases(std::mt19937& rng) {
  std::vector<PoroCase> cases;
  auto add = [&](std::string name, CellType u, CellType p, int dim, std::vector<std::string> tissue,
                 std::string porosity, std::string permeability, double tau, bool symmetric) {
    PoroCase c;
    c.name = std::move(name);
    c.material = make_material(tissue, random_frame(rng));
    c.perfusion = make_perfusion(porosity, permeability);
    c.in.type = u;
    c.in.ncomp = dim;
    c.in.u_space = &tabulate(u, 4);
    c.in.p_space = &tabulate(p, 4);
    c.in.X = random_geometry(u, dim, 1.0, 0.03, rng);
    c.in.u = smooth_displacement(c.in.X, dim, rng);
    c.u_n = 0.5 * smooth_displacement(c.in.X, dim, rng);
    const int np = corner_count(u);
    c.in.p = Eigen::VectorXd::Random(np);  // kPa
    c.p_n = Eigen::VectorXd::Random(np);
    c.in.dt = c.darcy.dt = 0.3;
    c.darcy.theta = 0.66;
    c.darcy.tau = tau;
    c.symmetric = symmetric;
    cases.push_back(std::move(c));
  };
  add("Tet4 P1-P1 stabilised, neo_hooke porosity, Kozeny-Carman", CellType::Tet4, CellType::Tet4, 3,
      {"mooney_rivlin_isochoric", "volumetric_penalty"}, "neo_hooke", "kozeny_carman", 1e-3, false);
  add("Tet10/Tet4 Taylor-Hood, incompressible, orthotropic", CellType::Tet10, CellType::Tet4, 3, {"neo_hooke"},
      "incompressible", "orthotropic", 0.0, true);
  add("Hex8 P1-P1, linear porosity, transversely isotropic", CellType::Hex8, CellType::Hex8, 3, {"neo_hooke"}, "linear",
      "transversely_isotropic", 2e-3, false);
  add("Tri6/Tri3 2D Taylor-Hood, incompressible, isotropic", CellType::Tri6, CellType::Tri3, 2, {"neo_hooke"},
      "incompressible", "isotropic", 0.0, true);
  add("Quad4 2D P1-P1, constant porosity", CellType::Quad4, CellType::Quad4, 2, {"neo_hooke"}, "constant",
      "isotropic", 1e-3, false);
  return cases;
}

}  // namespace

TEST(DarcyKernels, CellTangentMatchesFiniteDifferences) {
  std::mt19937 rng(99);
  auto cases = poro_cases(rng);
  for (auto& c : cases) {
    SCOPED_TRACE(c.name);
    prepare(c);
    const Eigen::VectorXd x0 = cell_dofs(c.in);
    const SolidCellOutput out = run_cell(c.in, x0, true, &c.darcy);
    ASSERT_TRUE(out.porosity_ok);
    ASSERT_GT(out.min_J, 0.7);
    const Eigen::MatrixXd Kfd = fd_jacobian([&](const Eigen::VectorXd& x) { return run_cell(c.in, x, false, &c.darcy).R; },
                                            x0, 1e-5);
    const Eigen::Index np = c.in.p.size(), nu = x0.size() - np;
    // Each block against its own scale: the pressure rows are volumes, the others forces.
    for (auto [r0, nr, c0, nc] : {std::array<Eigen::Index, 4>{0, nu, 0, nu}, {0, nu, nu, np}, {nu, np, 0, nu},
                                   {nu, np, nu, np}}) {
      const Eigen::MatrixXd K = out.K.block(r0, c0, nr, nc), F = Kfd.block(r0, c0, nr, nc);
      ASSERT_GT(K.norm(), 0.0);
      EXPECT_LT((K - F).norm() / K.norm(), 1e-6) << "block rows " << r0 << " cols " << c0;
    }
    const Eigen::MatrixXd up = out.K.topRightCorner(nu, np), pu = out.K.bottomLeftCorner(np, nu);
    if (c.symmetric) EXPECT_LT((up - pu.transpose()).norm() / up.norm(), 1e-10);
    else EXPECT_GT((up - pu.transpose()).norm() / up.norm(), 1e-8);  // the check above can fail
  }
}

// With u = u_n and p = p_n there is no change of fluid content: a uniform pressure gives no
// flux either, so the mass-balance rows vanish, and the momentum rows carry -p J C^-1 only.
TEST(DarcyKernels, UniformPressureAtRestHasNoFlux) {
  std::mt19937 rng(3);
  auto cases = poro_cases(rng);
  for (auto& c : cases) {
    SCOPED_TRACE(c.name);
    c.in.u.setZero();
    c.u_n.setZero();
    c.in.p.setConstant(0.7);
    c.p_n = c.in.p;
    prepare(c);
    SolidCellOutput out;
    solid_cell(c.in, &c.darcy, false, out);
    const Eigen::Index np = c.in.p.size();
    EXPECT_LT(out.R.tail(np).norm(), 1e-15);
    EXPECT_GT(out.R.head(out.R.size() - np).norm(), 1e-3);
    // A pressure gradient drives a flux: the rows no longer vanish (the check above can fail).
    c.in.p(0) += 1.0;
    c.p_n(0) += 1.0;
    prepare(c);
    solid_cell(c.in, &c.darcy, false, out);
    EXPECT_GT(out.R.tail(np).norm(), 1e-8);
  }
}

// The residual does not depend on whether the tangent is computed, bit for bit (modified Newton
// and line searches evaluate residuals only): every solid and poroelastic case above, and the
// porous heart's tissue (Mooney-Rivlin + viscous + penalty + active stress) with fibers, an active
// tension and a history.
TEST(SolidKernels, ResidualIsBitIdenticalWithoutTangent) {
  // Both evaluations start from the history state_n (empty: none) and write their own.
  auto check = [](SolidCellInput in, const DarcyCellInput* darcy, const std::vector<double>& state_n) {
    std::vector<double> with(state_n.size()), without(state_n.size());
    in.state_n = state_n;
    SolidCellOutput a, b;
    in.state = with;
    solid_cell(in, darcy, true, a);
    in.state = without;
    solid_cell(in, darcy, false, b);
    ASSERT_GT(a.R.norm(), 0.0);
    EXPECT_TRUE(a.R == b.R) << "max |R - R_residual_only| = " << (a.R - b.R).cwiseAbs().maxCoeff();
    EXPECT_EQ(a.min_J, b.min_J);
    EXPECT_EQ(a.porosity_ok, b.porosity_ok);
    EXPECT_EQ(with, without);
  };
  std::mt19937 rng(515);
  auto cells = cell_cases(rng);
  for (auto& c : cells) {
    SCOPED_TRACE(c.name);
    c.in.material = &c.material;
    check(c.in, nullptr, {});
  }
  auto poro = poro_cases(rng);
  for (auto& c : poro) {
    SCOPED_TRACE(c.name);
    prepare(c);
    check(c.in, &c.darcy, {});
  }
  SCOPED_TRACE("porous heart tissue, Tet4 P1-P1");
  PoroCase& c = poro.front();
  c.material = make_material({"mooney_rivlin_isochoric", "viscous", "volumetric_penalty", "active_fiber_stress"},
                             random_frame(rng));
  c.in.Ta = 35.0;
  c.in.t = 0.2;
  c.in.state_stride = c.material.state_size();
  prepare(c);
  const std::size_t stride = static_cast<std::size_t>(c.in.state_stride);
  std::vector<double> state_n(c.in.u_space->rule->weights.size() * stride);
  for (std::size_t k = 0; k < state_n.size(); k += stride)
    c.material.initial_state(std::span<double>(state_n).subspan(k, stride));
  check(c.in, &c.darcy, state_n);
}

// On a Tet4 F is the same at every point, and solid_cell evaluates the isotropic parts there once
// and integrates the stress before its divergence. Against the plain quadrature written out here:
// R_a = sum_q w_q det J0 (F S_q) Grad N_a, with S_q the sum of every part at point q (its own
// fibre frame and tension), Grad N from the corners' edge matrix; each point keeps its history.
TEST(SolidKernels, LinearCellMatchesPlainQuadratureOfItsPoints) {
  std::mt19937 rng(77);
  const Material material =
      make_material({"mooney_rivlin_isochoric", "viscous", "volumetric_penalty", "active_fiber_stress"});
  SolidCellInput in;
  in.type = CellType::Tet4;
  in.u_space = &tabulate(CellType::Tet4, 2);
  in.material = &material;
  in.X = random_geometry(CellType::Tet4, 3, 1.0, 0.05, rng);
  in.u = smooth_displacement(in.X, 3, rng);
  in.t = 0.2;
  in.dt = 1e-3;
  const std::size_t nq = in.u_space->rule->weights.size();
  ASSERT_EQ(nq, 4u);
  std::vector<FiberFrame> frames;
  for (std::size_t q = 0; q < nq; ++q) frames.push_back(random_frame(rng));
  const std::vector<double> tensions = {10.0, 25.0, 40.0, 55.0};
  in.frames = frames;
  in.point_Ta = tensions;
  in.state_stride = material.state_size();
  ASSERT_EQ(in.state_stride, 6);
  // The last step's C, the same at every point (an affine cell): C_n = F_n^T F_n, F_n = I + 0.01 A.
  Mat3 A = Mat3::Random();
  const Mat3 Fn = Mat3::Identity() + 0.01 * A, Cn = Fn.transpose() * Fn;
  std::vector<double> state_n, state(nq * 6, 0.0);
  for (std::size_t q = 0; q < nq; ++q)
    state_n.insert(state_n.end(), {Cn(0, 0), Cn(1, 1), Cn(2, 2), Cn(0, 1), Cn(1, 2), Cn(0, 2)});
  in.state_n = state_n;
  in.state = state;
  SolidCellOutput out;
  solid_cell(in, nullptr, false, out);

  Mat3 J0;  // columns X_a - X_0
  for (int a = 1; a < 4; ++a) J0.col(a - 1) = (in.X.row(a) - in.X.row(0)).transpose();
  const Mat3 G = J0.inverse();  // row a - 1: Grad N_a, a = 1..3; Grad N_0 = -(their sum)
  Eigen::Matrix<double, 4, 3> grad;
  grad.bottomRows(3) = G;
  grad.row(0) = -G.colwise().sum();
  const Mat3 F = Mat3::Identity() + in.u.transpose() * grad;
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(12);
  for (std::size_t q = 0; q < nq; ++q) {
    Mat3 S = Mat3::Zero();
    for (const auto& part : material.parts) {
      TissuePoint pt;
      pt.F = F;
      pt.frame = frames[q];
      pt.Ta = tensions[q];
      pt.t = in.t;
      pt.dt = in.dt;
      pt.tangent = false;
      std::vector<double> own(static_cast<std::size_t>(part.model->state_size()));
      if (!own.empty()) {
        pt.state_n = std::span<const double>(state_n).subspan(q * 6, 6);
        pt.state = own;
      }
      TissueResponse r;
      part.model->evaluate(pt, r);
      S += r.S;
    }
    const Mat3 P = F * S;
    const double w = in.u_space->rule->weights[q] * J0.determinant();
    for (int a = 0; a < 4; ++a) expected.segment<3>(3 * a) += w * P * grad.row(a).transpose();
  }
  ASSERT_GT(expected.norm(), 0.0);
  EXPECT_LT((out.R - expected).norm() / expected.norm(), 1e-12);
  const Mat3 C = F.transpose() * F;
  for (std::size_t q = 0; q < nq; ++q) {
    SCOPED_TRACE(q);
    const double c[6] = {C(0, 0), C(1, 1), C(2, 2), C(0, 1), C(1, 2), C(0, 2)};
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(state[q * 6 + static_cast<std::size_t>(k)], c[k], 1e-14);
  }
}

// P1-P1 with the pressure projection (solid_terms.hpp): the pressure block is -S/mu with S the
// cell's mass matrix minus its mean part, against an independent S built here by Gauss
// quadrature of (N_a - 1/4)(N_b - 1/4) (exact for the linear N); the tangent matches finite
// differences and stays symmetric; a constant pressure is not touched.
TEST(SolidKernels, PressureProjectionOnLinearTetrahedra) {
  std::mt19937 rng(77);
  CellCase c;
  c.material = make_material({"neo_hooke_isochoric"});
  c.in.type = CellType::Tet4;
  c.in.u_space = &tabulate(CellType::Tet4, 2);
  c.in.p_space = &tabulate(CellType::Tet4, 2);
  c.in.X = random_geometry(CellType::Tet4, 3, 1.0, 0.05, rng);
  c.in.u = smooth_displacement(c.in.X, 3, rng);
  c.in.p = Eigen::Vector4d::Random();
  c.in.material = &c.material;
  const double mu = 2.5;
  c.in.pressure_projection = 1.0 / mu;
  const Eigen::VectorXd x0 = cell_dofs(c.in);
  const SolidCellOutput out = run_cell(c.in, x0, true);
  const Eigen::MatrixXd Kfd = fd_jacobian([&](const Eigen::VectorXd& x) { return run_cell(c.in, x, false).R; }, x0, 1e-6);
  EXPECT_LT((out.K - Kfd).norm() / out.K.norm(), 1e-6);
  EXPECT_LT((out.K - out.K.transpose()).norm() / out.K.norm(), 1e-10);

  const Tabulation& quad = tabulate(CellType::Tet4, 2);
  const double volume = std::abs((c.in.X.row(1) - c.in.X.row(0)).cross(c.in.X.row(2) - c.in.X.row(0)).dot(c.in.X.row(3) - c.in.X.row(0))) / 6.0;
  Eigen::Matrix4d S = Eigen::Matrix4d::Zero();
  double weights = 0.0;
  for (std::size_t q = 0; q < quad.rule->weights.size(); ++q) weights += quad.rule->weights[q];
  for (std::size_t q = 0; q < quad.rule->weights.size(); ++q) {
    const Eigen::Vector4d d = quad.N[q].array() - 0.25;
    S += (quad.rule->weights[q] / weights * volume) * d * d.transpose();
  }
  EXPECT_LT((out.K.bottomRightCorner(4, 4) + S / mu).norm(), 1e-12 * S.norm() / mu);

  c.in.p = Eigen::Vector4d::Constant(3.0);
  SolidCellOutput with, without;
  solid_cell(c.in, nullptr, false, with);
  c.in.pressure_projection = 0.0;
  solid_cell(c.in, nullptr, false, without);
  EXPECT_LT((with.R - without.R).norm(), 1e-12 * without.R.norm());
}

namespace {

// A tension that depends on the fibre stretch, T(lambda) = 40 + 300 (lambda - 1) + 500 (lambda - 1)^2
// kPa, as a stand-in for Land 2017 at the points (physics/stretch_tension.hpp).
class QuadraticStretchTension : public StretchTension {
 public:
  double tension(std::size_t, double lambda, double& dT_dlambda) const override {
    const double e = lambda - 1.0;
    dT_dlambda = 300.0 + 1000.0 * e;
    return 40.0 + 300.0 * e + 500.0 * e * e;
  }
  double last_tension(std::size_t) const override { return 0.0; }
};

}  // namespace

// The active stress with a stretch-dependent tension: dS/dE = dT/dlambda (f0 (x) f0) (x) (f0 (x)
// f0)/lambda in the cell's tangent, against differences of its residual (which evaluates T at each
// perturbed state's stretch); the stretch of each point is written where asked.
TEST(SolidKernels, StretchTensionTangentMatchesFiniteDifferences) {
  std::mt19937 rng(77);
  const QuadraticStretchTension tension;
  Material material = make_material({"neo_hooke", "active_fiber_stress"}, random_frame(rng));
  for (CellType type : {CellType::Hex8, CellType::Tet4}) {
    SCOPED_TRACE(cell_name(type));
    SolidCellInput in;
    in.type = type;
    in.u_space = &tabulate(type, 2);
    in.X = random_geometry(type, 3, 0.5, 0.05, rng);
    in.u = smooth_displacement(in.X, 3, rng);
    in.material = &material;
    in.stretch_tension = &tension;
    const Eigen::VectorXd x0 = cell_dofs(in);
    const SolidCellOutput out = run_cell(in, x0, true);
    const Eigen::MatrixXd Kfd =
        fd_jacobian([&](const Eigen::VectorXd& x) { return run_cell(in, x, false).R; }, x0, 1e-6);
    EXPECT_LT((out.K - Kfd).norm() / out.K.norm(), 1e-6);
    std::vector<double> stretch(in.u_space->rule->weights.size(), 0.0);
    in.stretch = stretch;
    run_cell(in, x0, false);
    for (double l : stretch) EXPECT_GT(std::abs(l - 1.0), 1e-4);  // |F f0| of the displaced cell
  }
}

// Output post-processing (output/cell_fields): under a homogeneous deformation u = (F - I) X the
// cell's mean J is det F, and its fluid volume with the constant porosity law is det F phi0 V, V
// the straight-sided tetrahedron's volume |det(X1 - X0, X2 - X0, X3 - X0)| / 6; on the affine Tet4
// (kinematics once) and on Tet10 (at every point).
TEST(CellFields, VolumeRatioAndFluidVolumeOfAHomogeneousDeformation) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Perfusion perfusion = make_perfusion("constant", "isotropic");
  const double phi0 = perfusion.porosity->reference_porosity();
  for (CellType type : {CellType::Tet4, CellType::Tet10}) {
    SolidCellInput in;
    in.type = type;
    in.u_space = &tabulate(type, 2);
    in.p_space = &tabulate(CellType::Tet4, 2);
    in.X = random_geometry(type, 3, 2.0, 0.0, rng);
    Mat3 F = Mat3::Identity();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) F(i, j) += u(rng);
    in.u = in.X * (F - Mat3::Identity()).transpose();
    in.p = Eigen::Vector4d::Constant(1.3);
    Mat3 edges;
    for (int k = 0; k < 3; ++k) edges.col(k) = (in.X.row(k + 1) - in.X.row(0)).transpose();
    const double V = std::abs(edges.determinant()) / 6.0;
    EXPECT_NEAR(cell_volume_ratio(in), F.determinant(), 1e-12) << cell_name(type);
    EXPECT_NEAR(cell_fluid_volume(in, perfusion), F.determinant() * phi0 * V, 1e-12 * V) << cell_name(type);
  }
}
