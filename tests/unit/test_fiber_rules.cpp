// Rule-based fibers (fibers/rule_ellipsoid, fibers/rule_ldrb) and the fiber-field file round trip
// (fibers/write_fibers -> fibers/vector_import).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "fibers/rule_ellipsoid.hpp"
#include "fibers/rule_ldrb.hpp"
#include "fibers/vector_import.hpp"
#include "fibers/write_fibers.hpp"
#include "mesh/read_mesh.hpp"
#include "mesh/topology.hpp"

using namespace poroheart;

namespace {

constexpr double kPi = std::numbers::pi;

void expect_orthonormal(const FiberFrame& fr) {
  EXPECT_NEAR(fr.f.norm(), 1.0, 1e-12);
  EXPECT_NEAR(fr.s.norm(), 1.0, 1e-12);
  EXPECT_NEAR(fr.f.dot(fr.s), 0.0, 1e-12);
  EXPECT_LT((fr.n - fr.f.cross(fr.s)).norm(), 1e-12);
}

// The Land ellipsoid mesh, coarse, made once.
const Mesh& ellipsoid_mesh() {
  static const Mesh mesh = [] {
    const auto dir = std::filesystem::temp_directory_path() / "poroheart_fiber_rules";
    std::filesystem::create_directories(dir);
    const auto file = dir / "ellipsoid_h3.msh";
    generate_mesh(std::filesystem::path(PORO_SOURCE_DIR) / "meshes" / "land_ellipsoid.geo", {{"h", 3.0}}, 1, file);
    Mesh m = read_mesh(file);
    keep_whole(m);
    build_topology(m);
    return m;
  }();
  return mesh;
}

// Helix angle of f (degrees) at a point X of a wall with unit outward normal n, as Bayer et al.
// 2012 measure it: from the counterclockwise circumferential direction e_c = e_l x e_t about the
// apex -> base axis +z towards the base, e_l = n x e_c (the wall's tangent pointing up its
// meridian). A fiber is a line: f and -f have one angle.
double helix_angle(const Vec3& f, const Vec3& X, const Vec3& n) {
  const Vec3 c = Vec3::UnitZ().cross(Vec3(X.x(), X.y(), 0.0)).normalized();
  const Vec3 l = n.cross(c);
  double a = std::atan2(f.dot(l), f.dot(c)) * 180.0 / kPi;
  if (a > 90.0) a -= 180.0;
  if (a < -90.0) a += 180.0;
  return a;
}

// The outward normal of the ellipsoid x^2/a^2 + y^2/a^2 + z^2/b^2 = 1 at X.
Vec3 ellipsoid_normal(const Vec3& X, double a, double b) {
  return Vec3(X.x() / (a * a), X.y() / (a * a), X.z() / (b * b)).normalized();
}

}  // namespace

// Land et al. 2015 P3: f = n(dx/du) sin(alpha) + n(dx/dv) cos(alpha), alpha = 90 - 180 t deg.
TEST(FiberRules, EllipsoidRuleFollowsLandProblem3) {
  const EllipsoidRule rule;  // 7/17 endo, 10/20 epi, +90 -> -90
  for (double u : {1.9, 2.4, 2.9})
    for (double v : {0.3, 2.0, -2.5})
      for (double t : {0.0, 0.25, 0.5, 1.0}) {
        SCOPED_TRACE("u " + std::to_string(u) + " v " + std::to_string(v) + " t " + std::to_string(t));
        const double a = 7 + 3 * t, b = 17 + 3 * t;
        const Vec3 X(a * std::sin(u) * std::cos(v), a * std::sin(u) * std::sin(v), b * std::cos(u));
        const FiberFrame fr = ellipsoid_frame(rule, X);
        expect_orthonormal(fr);
        const Vec3 eu = Vec3(a * std::cos(u) * std::cos(v), a * std::cos(u) * std::sin(v), -b * std::sin(u)).normalized();
        const Vec3 ev(-std::sin(v), std::cos(v), 0.0);
        const double alpha = (90.0 - 180.0 * t) * kPi / 180.0;
        EXPECT_LT((fr.f - (std::sin(alpha) * eu + std::cos(alpha) * ev)).norm(), 1e-9);
        // Land's e_u points towards the apex: his alpha is minus Bayer's helix angle (the same
        // handedness as ldrb with alpha_endo = -alpha). Not at |alpha| = 90, where the sign is moot.
        const Vec3 normal = ellipsoid_normal(X, a, b);
        if (std::abs(90.0 - 180.0 * t) < 89.0) EXPECT_NEAR(helix_angle(fr.f, X, normal), -(90.0 - 180.0 * t), 1e-6);
        // The sheet lies in the plane of f and the wall normal, across the wall.
        EXPECT_NEAR(std::abs(fr.n.dot(normal)), 0.0, 1e-9);
        EXPECT_GT(fr.s.dot(normal), 0.5);
      }
}

// LDRB on the ellipsoid: the helix angle, with its sign (Bayer's convention, see helix_angle), runs
// from alpha_endo at the endocardium to alpha_epi at the epicardium; every frame is orthonormal.
TEST(FiberRules, LdrbHelixAngleAcrossTheWall) {
  const Mesh& mesh = ellipsoid_mesh();
  LdrbRule rule;
  rule.endo = {"endo"};
  rule.epi = "epi";
  rule.base = "base";
  rule.alpha_endo = 60.0;
  rule.alpha_epi = -60.0;
  const FiberField field = ldrb_fibers(mesh, rule, MPI_COMM_SELF);
  ASSERT_EQ(field.frames.size(), mesh.X.size());
  EXPECT_EQ(field.filled, 0);
  for (const auto& fr : field.frames) expect_orthonormal(fr);
  // Away from the apex and the base (where the local axes turn), compare the helix angle.
  int checked = 0;
  // The surfaces of meshes/land_ellipsoid.geo: endo a = 7, b = 17 mm; epi a = 10, b = 20 mm.
  struct Wall {
    std::string surface;
    double want, a, b;
  };
  for (const Wall& w : {Wall{"endo", 60.0, 7.0, 17.0}, Wall{"epi", -60.0, 10.0, 20.0}})
    for (auto n : surface_nodes(mesh, surface_tag(mesh, w.surface))) {
      const Vec3& X = mesh.X[n];
      if (X.z() > 0.0 || X.z() < -12.0) continue;
      const double a = helix_angle(field.frames[n].f, X, ellipsoid_normal(X, w.a, w.b));
      EXPECT_NEAR(a, w.want, 12.0) << w.surface << " node " << n;
      ++checked;
    }
  EXPECT_GT(checked, 20);
  // Mid-wall fibers are nearly circumferential (the check above can fail: endo and epi differ).
  LdrbRule flat = rule;
  flat.alpha_endo = flat.alpha_epi = 0.0;
  const FiberField circ = ldrb_fibers(mesh, flat, MPI_COMM_SELF);
  for (auto n : surface_nodes(mesh, surface_tag(mesh, "endo"))) {
    const Vec3& X = mesh.X[n];
    if (X.z() > 0.0 || X.z() < -12.0) continue;
    EXPECT_LT(std::abs(helix_angle(circ.frames[n].f, X, ellipsoid_normal(X, 7.0, 17.0))), 12.0);
  }
}

TEST(FiberRules, WrittenFieldReadsBack) {
  const Mesh& mesh = ellipsoid_mesh();
  LdrbRule rule;
  rule.endo = {"endo"};
  rule.epi = "epi";
  rule.base = "base";
  const FiberField field = ldrb_fibers(mesh, rule, MPI_COMM_SELF);
  const auto file = std::filesystem::temp_directory_path() / "poroheart_fiber_rules" / "ldrb.vtu";
  write_fiber_field(file, mesh, field);
  const FiberField back = fibers_from_vtu(mesh, file);
  ASSERT_EQ(back.location, FiberField::Location::Node);
  ASSERT_EQ(back.frames.size(), field.frames.size());
  for (std::size_t i = 0; i < field.frames.size(); ++i) {
    EXPECT_LT((back.frames[i].f - field.frames[i].f).norm(), 1e-6);
    EXPECT_LT((back.frames[i].s - field.frames[i].s).norm(), 1e-6);
  }
}

// openCARP .lon: written and read back to the last digits (a cell field passes through unchanged).
TEST(FiberRules, LonRoundTripIsExact) {
  const Mesh& mesh = ellipsoid_mesh();
  FiberField field;
  field.location = FiberField::Location::Cell;
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const double a = 0.01 * static_cast<double>(c);
    field.frames.push_back(orthonormal_frame(Vec3(std::cos(a), std::sin(a), 0.3), Vec3(0.1, 0.2, 1.0)));
  }
  const auto file = std::filesystem::temp_directory_path() / "poroheart_fiber_rules" / "cells.lon";
  write_fiber_field(file, mesh, field);
  const FiberField back = fibers_from_lon(mesh, file);
  ASSERT_EQ(back.frames.size(), field.frames.size());
  double worst = 0.0;
  for (std::size_t c = 0; c < field.frames.size(); ++c)
    worst = std::max({worst, (back.frames[c].f - field.frames[c].f).norm(), (back.frames[c].s - field.frames[c].s).norm()});
  EXPECT_LT(worst, 1e-15);
}
