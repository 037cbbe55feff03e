// The dual mortar integrals (coupling/mortar_integration.hpp) on non-matching facet grids of one
// flat interface: the segments cover the slave side exactly, D^-1 M reproduces every linear field
// at the slave nodes (the patch test's discrete statement), and a master grid that does not face
// the slave side gives nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/mortar_integration.hpp"

namespace poroheart {
namespace {

// An n x n grid of the square [0, L]^2 at height z (3D facets: Quad4, or Tri3 split along a
// diagonal), nodes numbered from `first`; `up`: normals +z (else -z, as a facing side has them).
std::vector<MortarFacet> grid(int n, double L, double z, bool quads, bool up, std::int64_t first,
                              std::map<std::int64_t, Vec3>& X) {
  auto id = [&](int i, int j) { return first + i + (n + 1) * j; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) X[id(i, j)] = Vec3(L * i / n, L * j / n, z);
  std::vector<MortarFacet> out;
  auto add = [&](CellType type, std::vector<std::int64_t> nodes) {
    if (!up) std::reverse(nodes.begin(), nodes.end());
    MortarFacet f;
    f.type = type;
    for (std::size_t a = 0; a < nodes.size(); ++a) f.node[a] = nodes[a], f.X[a] = X[nodes[a]];
    out.push_back(f);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (quads) {
        add(CellType::Quad4, {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        add(CellType::Tri3, {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        add(CellType::Tri3, {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  return out;
}

// The same in 2D: n segments of [0, L] on the line y = y0.
std::vector<MortarFacet> line(int n, double L, double y0, bool up, std::int64_t first, std::map<std::int64_t, Vec3>& X) {
  std::vector<MortarFacet> out;
  for (int i = 0; i <= n; ++i) X[first + i] = Vec3(L * i / n, y0, 0.0);
  for (int i = 0; i < n; ++i) {
    MortarFacet f;
    f.type = CellType::Line2;
    const std::int64_t a = up ? first + i + 1 : first + i, b = up ? first + i : first + i + 1;
    f.node[0] = a, f.node[1] = b, f.X[0] = X[a], f.X[1] = X[b];
    out.push_back(f);
  }
  return out;
}

double linear_field(const Vec3& x) { return 0.3 + 1.7 * x.x() - 0.9 * x.y() + 0.4 * x.z(); }

// max over the slave nodes of |(D^-1 M f)_j - f(X_j)| for the linear field f.
double reproduction_error(const MortarMatrices& m, const std::map<std::int64_t, Vec3>& X) {
  std::map<std::int64_t, double> Pf;
  for (const auto& [jl, v] : m.M) Pf[jl.first] += v * linear_field(X.at(jl.second));
  double worst = 0.0;
  for (const auto& [j, d] : m.D) worst = std::max(worst, std::abs(Pf[j] / d - linear_field(X.at(j))));
  return worst;
}

TEST(Mortar, NonMatchingQuadGridsReproduceLinearFields) {
  std::map<std::int64_t, Vec3> X;
  const auto slave = grid(8, 10.0, 10.0, true, true, 0, X);
  const auto master = grid(5, 10.0, 10.0, true, false, 1000, X);
  const MortarMatrices m = mortar_matrices(slave, master, 0.5);
  EXPECT_NEAR(m.slave_area, 100.0, 1e-12);
  EXPECT_NEAR(m.covered_area, 100.0, 1e-10);
  EXPECT_EQ(m.D.size(), 81u);
  EXPECT_LT(reproduction_error(m, X), 1e-12);
}

TEST(Mortar, TrianglesOnQuadsReproduceLinearFields) {
  std::map<std::int64_t, Vec3> X;
  const auto slave = grid(7, 10.0, 0.0, false, true, 0, X);
  const auto master = grid(4, 10.0, 0.0, true, false, 1000, X);
  const MortarMatrices m = mortar_matrices(slave, master, 0.5);
  EXPECT_NEAR(m.covered_area, 100.0, 1e-10);
  EXPECT_LT(reproduction_error(m, X), 1e-12);
}

TEST(Mortar, LinesReproduceLinearFields) {
  std::map<std::int64_t, Vec3> X;
  const auto slave = line(8, 10.0, 10.0, true, 0, X);
  const auto master = line(5, 10.0, 10.0, false, 1000, X);
  const MortarMatrices m = mortar_matrices(slave, master, 0.5);
  EXPECT_NEAR(m.covered_area, 10.0, 1e-12);
  EXPECT_LT(reproduction_error(m, X), 1e-12);
}

TEST(Mortar, MatchingGridsGiveTheIdentity) {
  std::map<std::int64_t, Vec3> X;
  const auto slave = grid(4, 1.0, 0.0, true, true, 0, X);
  const auto master = grid(4, 1.0, 0.0, true, false, 1000, X);
  const MortarMatrices m = mortar_matrices(slave, master, 0.1);
  for (const auto& [jl, v] : m.M) {
    const bool same = (X.at(jl.first) - X.at(jl.second)).norm() < 1e-12;
    EXPECT_NEAR(v / m.D.at(jl.first), same ? 1.0 : 0.0, 1e-12);
  }
}

TEST(Mortar, AGridFacingAwayOrFarGivesNothing) {
  std::map<std::int64_t, Vec3> X;
  const auto slave = grid(3, 1.0, 0.0, true, true, 0, X);
  EXPECT_EQ(mortar_matrices(slave, grid(3, 1.0, 0.0, true, true, 1000, X), 0.1).covered_area, 0.0);  // same normal
  EXPECT_EQ(mortar_matrices(slave, grid(3, 1.0, 1.0, true, false, 2000, X), 0.1).covered_area, 0.0);  // too far
}

TEST(Mortar, AShiftedMasterCoversPartOfTheSlave) {
  std::map<std::int64_t, Vec3> X;
  const auto slave = line(4, 4.0, 0.0, true, 0, X);
  auto master = line(3, 3.0, 0.0, false, 1000, X);
  for (auto& f : master)
    for (auto& x : f.X) x.x() += 2.0;  // [2, 5] over [0, 4]: covers [2, 4]
  const MortarMatrices m = mortar_matrices(slave, master, 0.1);
  EXPECT_NEAR(m.covered_area, 2.0, 1e-12);
}

}  // namespace
}  // namespace poroheart
