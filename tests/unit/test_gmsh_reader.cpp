// Tests of read_gmsh: meshes generated on the fly with the gmsh command (MSH 2.2 / 4.1, ASCII and
// binary) or written by hand, plus the benchmark .geo files of meshes/.
#include "mesh/gmsh_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace fs = std::filesystem;
using poroheart::CellType;
using poroheart::InputError;
using poroheart::Mesh;
using poroheart::read_gmsh;

namespace {

// A fresh temp folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    path_ = fs::temp_directory_path() /
            ("poroheart_gmsh_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path operator/(const std::string& f) const { return path_ / f; }

 private:
  fs::path path_;
};

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

struct Format {
  double version;  // Mesh.MshFileVersion
  bool binary;
};

// Runs the gmsh command (as poroheart's generate_mesh does), its output to a log beside the mesh.
void run_gmsh(const fs::path& geo, const fs::path& msh, std::string options) {
  const std::string command = "gmsh '" + geo.string() + "' " + options + " -nt 1 -o '" + msh.string() + "' > '" +
                              msh.string() + ".log' 2>&1";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("gmsh failed: " + command);
}

// Meshes the .geo text `geo` with Gmsh and writes it in the given format.
fs::path generate(const TempDir& dir, const std::string& name, const std::string& geo, int dim,
                  int order, Format fmt) {
  const fs::path geo_path = dir / (name + ".geo");
  const fs::path msh_path = dir / (name + ".msh");
  write_text(geo_path, geo);
  run_gmsh(geo_path, msh_path,
           "-" + std::to_string(dim) + " -order " + std::to_string(order) + " -format " +
               (fmt.version < 3 ? "msh22" : "msh41") + (fmt.binary ? " -bin" : ""));
  return msh_path;
}

// Meshes a .geo file of the repository with -setnumber parameters.
fs::path generate_repo_geo(const TempDir& dir, const std::string& geo_file,
                           const std::map<std::string, double>& numbers, int order) {
  const fs::path src = fs::path(PORO_SOURCE_DIR) / "meshes" / geo_file;
  const fs::path msh_path = dir / (src.stem().string() + ".msh");
  std::string options = "-3 -order " + std::to_string(order) + " -format msh41";
  for (const auto& [k, v] : numbers) options += " -setnumber " + k + " " + std::to_string(v);
  run_gmsh(src, msh_path, options);
  return msh_path;
}

double tet_volume(const Mesh& m, std::size_t c) {
  const auto n = m.cells.cell(c);
  const Eigen::Vector3d a = m.X[n[1]] - m.X[n[0]], b = m.X[n[2]] - m.X[n[0]],
                        d = m.X[n[3]] - m.X[n[0]];
  return a.cross(b).dot(d) / 6.0;
}

double total_tet_volume(const Mesh& m) {
  double v = 0;
  for (std::size_t c = 0; c < m.cells.size(); ++c) v += tet_volume(m, c);
  return v;
}

// Structured box [0,2]x[0,1]x[0,1], 4x2x2 hexahedra split into 6 tets each (or kept as hexes
// with recombine = true); physical groups: volume "tissue" (tag 1), surfaces "x0" (2), "x1" (3),
// "z0" (4), and "bottom_and_left" (5) = z0 and x0 again (facets in two groups).
std::string box_geo(bool recombine) {
  std::string g = R"(
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 2, 1, 1};
e = 1e-6;
curves() = Curve{:};
For i In {0 : #curves() - 1}
  bb() = BoundingBox Curve{curves(i)};
  If (bb(3) - bb(0) > 1.5)
    Transfinite Curve{curves(i)} = 5;  // along x: 4 divisions
  Else
    Transfinite Curve{curves(i)} = 3;  // along y or z: 2 divisions
  EndIf
EndFor
Transfinite Surface{:};
Transfinite Volume{1};
)";
  if (recombine) g += "Recombine Surface{:};\nRecombine Volume{1};\n";
  g += R"(
Physical Volume("tissue", 1) = {1};
Physical Surface("x0", 2) = Surface In BoundingBox{-e, -e, -e, e, 1 + e, 1 + e};
Physical Surface("x1", 3) = Surface In BoundingBox{2 - e, -e, -e, 2 + e, 1 + e, 1 + e};
Physical Surface("z0", 4) = Surface In BoundingBox{-e, -e, -e, 2 + e, 1 + e, e};
Physical Surface("bottom_and_left", 5) = {Surface In BoundingBox{-e, -e, -e, 2 + e, 1 + e, e},
                                          Surface In BoundingBox{-e, -e, -e, e, 1 + e, 1 + e}};
)";
  return g;
}

std::size_t count_tag(const poroheart::CellBlock& b, int tag) {
  std::size_t n = 0;
  for (int t : b.tags) n += t == tag;
  return n;
}

// Every node of every facet with tag `tag` satisfies coordinate `axis` == value.
bool facets_on_plane(const Mesh& m, int tag, int axis, double value) {
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    if (m.facets.tags[f] != tag) continue;
    for (auto n : m.facets.cell(f))
      if (std::abs(m.X[n][axis] - value) > 1e-12) return false;
  }
  return true;
}

void expect_error_mentions(const fs::path& file, const std::vector<std::string>& words) {
  try {
    read_gmsh(file.string());
    ADD_FAILURE() << "read_gmsh(" << file << ") did not throw";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    for (const auto& w : words) EXPECT_NE(msg.find(w), std::string::npos) << "'" << w << "' not in: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "read_gmsh(" << file << ") threw a non-InputError: " << e.what();
  }
}

const std::string kMshHeader = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";

}  // namespace

// ---- Box meshes in all four formats, orders 1 and 2 -------------------------------------------

class GmshBox : public ::testing::TestWithParam<std::tuple<Format, int>> {};

TEST_P(GmshBox, ReadsTetBox) {
  const auto [fmt, order] = GetParam();
  TempDir dir;
  const auto file = generate(dir, "box", box_geo(false), 3, order, fmt);
  const Mesh m = read_gmsh(file.string());

  EXPECT_EQ(m.source, file.string());
  EXPECT_EQ(m.dim, 3);
  EXPECT_EQ(m.cells.type, order == 1 ? CellType::Tet4 : CellType::Tet10);
  EXPECT_EQ(m.facets.type, order == 1 ? CellType::Tri3 : CellType::Tri6);
  // 4 x 2 x 2 hexahedra, 6 tets each; P1 nodes 5 x 3 x 3, P2 nodes 9 x 5 x 5.
  EXPECT_EQ(m.cells.size(), 96u);
  EXPECT_EQ(m.X.size(), order == 1 ? 45u : 225u);
  EXPECT_EQ(m.cells.nodes.size(), m.cells.size() * (order == 1 ? 4u : 10u));
  EXPECT_NEAR(total_tet_volume(m), 2.0, 1e-12);
  for (std::size_t c = 0; c < m.cells.size(); ++c) EXPECT_GT(tet_volume(m, c), 0.0);
  for (int t : m.cells.tags) EXPECT_EQ(t, 1);

  const std::map<std::string, int> regions{{"tissue", 1}};
  const std::map<std::string, int> surfaces{{"x0", 2}, {"x1", 3}, {"z0", 4}, {"bottom_and_left", 5}};
  EXPECT_EQ(m.region_names, regions);
  EXPECT_EQ(m.surface_names, surfaces);

  // x = 0 face: 2 x 2 squares -> 8 triangles; z = 0 face: 4 x 2 -> 16; group 5 = both, again.
  EXPECT_EQ(count_tag(m.facets, 2), 8u);
  EXPECT_EQ(count_tag(m.facets, 3), 8u);
  EXPECT_EQ(count_tag(m.facets, 4), 16u);
  EXPECT_EQ(count_tag(m.facets, 5), 24u);
  EXPECT_EQ(m.facets.size(), 56u);
  EXPECT_TRUE(facets_on_plane(m, 2, 0, 0.0));
  EXPECT_TRUE(facets_on_plane(m, 3, 0, 2.0));
  EXPECT_TRUE(facets_on_plane(m, 4, 2, 0.0));

  // Node ids are 0-based, contiguous and all used.
  std::vector<char> used(m.X.size(), 0);
  for (auto n : m.cells.nodes) {
    ASSERT_GE(n, 0);
    ASSERT_LT(n, static_cast<std::int64_t>(m.X.size()));
    used[static_cast<std::size_t>(n)] = 1;
  }
  for (char u : used) EXPECT_TRUE(u);

  if (order == 2) {
    // VTK order: mid-edge nodes 4..9 on edges (0,1) (1,2) (2,0) (0,3) (1,3) (2,3); in particular
    // node 8 at the midpoint of corners 1 and 3 (Gmsh stores it at local 9).
    const int edges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
    for (std::size_t c = 0; c < m.cells.size(); ++c) {
      const auto n = m.cells.cell(c);
      for (int k = 0; k < 6; ++k) {
        const Eigen::Vector3d mid = 0.5 * (m.X[n[edges[k][0]]] + m.X[n[edges[k][1]]]);
        ASSERT_LT((m.X[n[4 + k]] - mid).norm(), 1e-12) << "cell " << c << " node " << 4 + k;
      }
    }
    // Tri6 facets: mid-edge nodes 3..5 on edges (0,1) (1,2) (2,0).
    for (std::size_t f = 0; f < m.facets.size(); ++f) {
      const auto n = m.facets.cell(f);
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d mid = 0.5 * (m.X[n[k]] + m.X[n[(k + 1) % 3]]);
        ASSERT_LT((m.X[n[3 + k]] - mid).norm(), 1e-12) << "facet " << f;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Formats, GmshBox,
    ::testing::Combine(::testing::Values(Format{2.2, false}, Format{2.2, true}, Format{4.1, false},
                                         Format{4.1, true}),
                       ::testing::Values(1, 2)),
    [](const auto& p) {
      const Format f = std::get<0>(p.param);
      return std::string(f.version < 3 ? "v22" : "v41") + (f.binary ? "_binary" : "_ascii") +
             "_order" + std::to_string(std::get<1>(p.param));
    });

TEST(GmshReader, ReadsHexBox) {
  TempDir dir;
  const auto file = generate(dir, "hexbox", box_geo(true), 3, 1, {4.1, false});
  const Mesh m = read_gmsh(file.string());
  EXPECT_EQ(m.cells.type, CellType::Hex8);
  EXPECT_EQ(m.facets.type, CellType::Quad4);
  EXPECT_EQ(m.cells.size(), 16u);
  EXPECT_EQ(m.X.size(), 45u);
  EXPECT_EQ(count_tag(m.facets, 2), 4u);
  EXPECT_EQ(count_tag(m.facets, 4), 8u);
  // VTK/Gmsh hexahedron: bottom face 0-1-2-3 counter-clockwise, top 4-5-6-7 above it; all 12
  // edges are grid edges (length 0.5 in this grid), and (1-0) x (3-0) points to 4-0.
  const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                            {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    const auto n = m.cells.cell(c);
    for (const auto& e : edges) EXPECT_NEAR((m.X[n[e[0]]] - m.X[n[e[1]]]).norm(), 0.5, 1e-12);
    const Eigen::Vector3d a = m.X[n[1]] - m.X[n[0]], b = m.X[n[3]] - m.X[n[0]],
                          up = m.X[n[4]] - m.X[n[0]];
    EXPECT_GT(a.cross(b).dot(up), 0.0);
  }
}

// Hex27 in VTK's order (mesh/mesh.hpp): every higher node where VTK puts it, at the mean of the
// corners it belongs to (an edge's ends, a face's four corners, all eight); facets Quad9.
TEST(GmshReader, ReadsTriquadraticHexBox) {
  TempDir dir;
  const auto file = generate(dir, "hex27box", box_geo(true), 3, 2, {4.1, false});
  const Mesh m = read_gmsh(file.string());
  ASSERT_EQ(m.cells.type, CellType::Hex27);
  EXPECT_EQ(m.facets.type, CellType::Quad9);
  EXPECT_EQ(m.cells.size(), 16u);
  const std::vector<std::vector<int>> vtk_higher = {
      {0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7},
      {0, 3, 7, 4}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 2, 6, 7}, {0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 2, 3, 4, 5, 6, 7}};
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    const auto n = m.cells.cell(c);
    for (std::size_t k = 0; k < vtk_higher.size(); ++k) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int a : vtk_higher[k]) mean += m.X[n[a]];
      mean /= static_cast<double>(vtk_higher[k].size());
      EXPECT_LT((m.X[n[8 + k]] - mean).norm(), 1e-12) << "cell " << c << " node " << 8 + k;
    }
  }
  for (std::size_t f = 0; f < m.facets.size(); ++f) {  // Quad9: mid-edge nodes, then the centre
    const auto n = m.facets.cell(f);
    EXPECT_LT((m.X[n[4]] - 0.5 * (m.X[n[0]] + m.X[n[1]])).norm(), 1e-12);
    EXPECT_LT((m.X[n[8]] - 0.25 * (m.X[n[0]] + m.X[n[1]] + m.X[n[2]] + m.X[n[3]])).norm(), 1e-12);
  }
}

TEST(GmshReader, Reads2DTrianglesAndQuads) {
  for (bool quads : {false, true}) {
    TempDir dir;
    std::string geo = R"(
Point(1) = {0, 0, 0}; Point(2) = {3, 0, 0}; Point(3) = {3, 2, 0}; Point(4) = {0, 2, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 3} = 4; Transfinite Curve{2, 4} = 3;
Transfinite Surface{1};
Physical Surface("tissue", 7) = {1};
Physical Curve("left", 8) = {4};
Physical Curve("bottom", 9) = {1};
Physical Point("corner", 10) = {1};
)";
    if (quads) geo += "Recombine Surface{1};\n";
    const auto file = generate(dir, quads ? "quads" : "tris", geo, 2, 1, {4.1, false});
    const Mesh m = read_gmsh(file.string());
    EXPECT_EQ(m.dim, 2);
    EXPECT_EQ(m.cells.type, quads ? CellType::Quad4 : CellType::Tri3);
    EXPECT_EQ(m.facets.type, CellType::Line2);
    EXPECT_EQ(m.cells.size(), quads ? 6u : 12u);
    EXPECT_EQ(m.X.size(), 12u);
    EXPECT_EQ(count_tag(m.facets, 8), 2u);
    EXPECT_EQ(count_tag(m.facets, 9), 3u);
    EXPECT_TRUE(facets_on_plane(m, 8, 0, 0.0));
    EXPECT_TRUE(facets_on_plane(m, 9, 1, 0.0));
    const std::map<std::string, int> regions{{"tissue", 7}};
    const std::map<std::string, int> surfaces{{"bottom", 9}, {"left", 8}};  // points ignored
    EXPECT_EQ(m.region_names, regions);
    EXPECT_EQ(m.surface_names, surfaces);
    double area = 0;
    for (std::size_t c = 0; c < m.cells.size(); ++c) {
      const auto n = m.cells.cell(c);
      for (std::size_t k = 0; k < n.size(); ++k) {  // shoelace: also orientation
        const auto& p = m.X[n[k]];
        const auto& q = m.X[n[(k + 1) % n.size()]];
        area += 0.5 * (p.x() * q.y() - q.x() * p.y());
      }
    }
    EXPECT_NEAR(area, 6.0, 1e-12);
    for (const auto& x : m.X) EXPECT_EQ(x.z(), 0.0);
  }
}

TEST(GmshReader, UnnamedGroupsAndUnusedNodes) {
  TempDir dir;
  // Two disjoint tets; only the first is in a physical group, which has no name.
  const auto file = dir / "unnamed.msh";
  write_text(file, kMshHeader + R"($Nodes
8
1 0 0 0
2 1 0 0
3 0 1 0
4 0 0 1
5 5 0 0
6 6 0 0
7 5 1 0
8 5 0 1
$EndNodes
$Elements
3
1 4 2 3 1 1 2 3 4
2 4 2 0 2 5 6 7 8
3 2 2 6 1 1 3 2
$EndElements
)");
  const Mesh m = read_gmsh(file.string());
  EXPECT_EQ(m.cells.size(), 1u);
  EXPECT_EQ(m.X.size(), 4u);
  EXPECT_EQ(m.region_names, (std::map<std::string, int>{{"tag3", 3}}));
  EXPECT_EQ(m.surface_names, (std::map<std::string, int>{{"tag6", 6}}));
  ASSERT_EQ(m.facets.size(), 1u);
  EXPECT_EQ(m.facets.tags[0], 6);
  EXPECT_NEAR(tet_volume(m, 0), 1.0 / 6.0, 1e-15);
}

// ---- The benchmark geometries of meshes/ --------------------------------------------------------

TEST(GmshReader, LandBeamGeo) {
  for (int order : {1, 2}) {
    TempDir dir;
    const auto file = generate_repo_geo(dir, "land_beam.geo", {{"N", 20}}, order);
    const Mesh m = read_gmsh(file.string());
    EXPECT_EQ(m.cells.type, order == 1 ? CellType::Tet4 : CellType::Tet10);
    EXPECT_EQ(m.cells.size(), 6u * 20 * 2 * 2);
    EXPECT_EQ(m.X.size(), order == 1 ? 21u * 3 * 3 : 41u * 5 * 5);
    EXPECT_NEAR(total_tet_volume(m), 10.0, 1e-10);
    const std::map<std::string, int> regions{{"tissue", 1}};
    EXPECT_EQ(m.region_names, regions);
    const std::map<std::string, int> surfaces{{"x0", 2}, {"x1", 3}, {"y0", 4},
                                              {"y1", 5}, {"z0", 6}, {"z1", 7}};
    EXPECT_EQ(m.surface_names, surfaces);
    EXPECT_TRUE(facets_on_plane(m, 2, 0, 0.0));
    EXPECT_TRUE(facets_on_plane(m, 3, 0, 10.0));
    EXPECT_TRUE(facets_on_plane(m, 4, 1, 0.0));
    EXPECT_TRUE(facets_on_plane(m, 5, 1, 1.0));
    EXPECT_TRUE(facets_on_plane(m, 6, 2, 0.0));
    EXPECT_TRUE(facets_on_plane(m, 7, 2, 1.0));
    EXPECT_EQ(count_tag(m.facets, 2), 2u * 2 * 2);
    EXPECT_EQ(count_tag(m.facets, 6), 2u * 20 * 2);
  }
}

TEST(GmshReader, LandEllipsoidGeo) {
  TempDir dir;
  const auto file = generate_repo_geo(dir, "land_ellipsoid.geo", {{"h", 3.0}}, 2);
  const Mesh m = read_gmsh(file.string());
  EXPECT_EQ(m.cells.type, CellType::Tet10);
  const std::map<std::string, int> surfaces{{"base", 2}, {"endo", 3}, {"epi", 4}};
  EXPECT_EQ(m.surface_names, surfaces);
  EXPECT_EQ(m.region_names, (std::map<std::string, int>{{"tissue", 1}}));
  // Exact volume of the truncated shell: pi a^2 [(5 + c) - (125 + c^3) / (3 c^2)], epi - endo.
  auto cap = [](double a, double c) {
    return std::numbers::pi * a * a * ((5 + c) - (125 + c * c * c) / (3 * c * c));
  };
  const double exact = cap(10, 20) - cap(7, 17);
  EXPECT_NEAR(total_tet_volume(m) / exact, 1.0, 0.03);  // straight-sided volume, coarse mesh
  // Curved boundary: all nodes of the endo/epi facets (mid-edge ones too) on the ellipsoids,
  // base facets in z = 5.
  std::size_t counted[3] = {0, 0, 0};
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    const int t = m.facets.tags[f];
    for (auto n : m.facets.cell(f)) {
      const auto& x = m.X[n];
      const double r2 = x.x() * x.x() + x.y() * x.y();
      if (t == 3) {
        EXPECT_NEAR(r2 / 49 + x.z() * x.z() / 289, 1.0, 1e-6);
      } else if (t == 4) {
        EXPECT_NEAR(r2 / 100 + x.z() * x.z() / 400, 1.0, 1e-6);
      } else {
        EXPECT_NEAR(x.z(), 5.0, 1e-9);
      }
    }
    ++counted[t - 2];
  }
  EXPECT_GT(counted[0], 0u);
  EXPECT_GT(counted[1], 0u);
  EXPECT_GT(counted[2], 0u);
  // A mid-edge node of an endo facet is off the straight chord (the mesh is really curved).
  double max_bulge = 0;
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    if (m.facets.tags[f] != 3) continue;
    const auto n = m.facets.cell(f);
    max_bulge = std::max(max_bulge, (m.X[n[3]] - 0.5 * (m.X[n[0]] + m.X[n[1]])).norm());
  }
  EXPECT_GT(max_bulge, 1e-3);
}

// ---- Errors -------------------------------------------------------------------------------------

TEST(GmshReaderErrors, MissingFile) {
  TempDir dir;
  expect_error_mentions(dir / "does_not_exist.msh", {"not found"});
}

TEST(GmshReaderErrors, GarbageFiles) {
  TempDir dir;
  const auto text = dir / "garbage.msh";
  write_text(text, "this is not a mesh\nPoint(1) = {0, 0, 0};\n");
  expect_error_mentions(text, {"$MeshFormat"});
  const auto binary = dir / "garbage_binary.msh";
  write_text(binary, std::string("\x7f\x45\x4c\x46\x02\x01\x01\x00\x00\xff", 10));
  expect_error_mentions(binary, {"$MeshFormat"});
  const auto empty = dir / "empty.msh";
  write_text(empty, "");
  expect_error_mentions(empty, {"empty"});
  const auto version = dir / "v3.msh";
  write_text(version, "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n");
  expect_error_mentions(version, {"version 3"});
  // A real mesh cut in the middle of the nodes.
  const auto whole = generate(dir, "whole", box_geo(false), 3, 1, {4.1, false});
  std::ifstream in(whole, std::ios::binary);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto cut = dir / "truncated.msh";
  write_text(cut, content.substr(0, content.find("$Nodes") + 200));
  expect_error_mentions(cut, {"Gmsh could not read"});
  // The reader still works after these (Gmsh initialize/finalize stayed balanced).
  EXPECT_EQ(read_gmsh(whole.string()).cells.size(), 96u);
}

TEST(GmshReaderErrors, InvertedTet) {
  TempDir dir;
  const auto file = dir / "inverted.msh";
  // Cell 0 is positive (volume 1/6); cell 1 is inverted, signed volume -1/3.
  write_text(file, kMshHeader + R"($PhysicalNames
1
3 1 "tissue"
$EndPhysicalNames
$Nodes
5
1 0 0 0
2 1 0 0
3 0 1 0
4 0 0 1
5 1 1 1
$EndNodes
$Elements
2
10 4 2 1 1 1 2 3 4
11 4 2 1 1 2 4 3 5
$EndElements
)");
  expect_error_mentions(file, {"inverted", "cell 1", "Gmsh element 11", "-0.333333"});
}

TEST(GmshReaderErrors, DegenerateTet) {
  TempDir dir;
  const auto file = dir / "flat.msh";
  write_text(file, kMshHeader + R"($Nodes
4
1 0 0 0
2 1 0 0
3 0 1 0
4 1 1 0
$EndNodes
$Elements
1
1 4 2 1 1 1 2 3 4
$EndElements
)");
  expect_error_mentions(file, {"degenerate", "cell 0"});
}

TEST(GmshReaderErrors, ClockwiseTriangle) {
  TempDir dir;
  const auto file = dir / "clockwise.msh";
  write_text(file, kMshHeader + R"($Nodes
3
1 0 0 0
2 1 0 0
3 0 1 0
$EndNodes
$Elements
1
1 2 2 1 1 1 3 2
$EndElements
)");
  expect_error_mentions(file, {"inverted", "counter-clockwise"});
}

TEST(GmshReaderErrors, SurfaceMeshOffThePlane) {
  TempDir dir;
  const auto file = dir / "tilted.msh";
  write_text(file, kMshHeader + R"($Nodes
3
1 0 0 0
2 1 0 0
3 0 1 1
$EndNodes
$Elements
1
1 2 2 1 1 1 2 3
$EndElements
)");
  expect_error_mentions(file, {"z = 0"});
}

TEST(GmshReaderErrors, NoPhysicalGroups) {
  TempDir dir;
  const auto file = dir / "nogroups.msh";
  write_text(file, kMshHeader + R"($Nodes
4
1 0 0 0
2 1 0 0
3 0 1 0
4 0 0 1
$EndNodes
$Elements
1
1 4 2 0 1 1 2 3 4
$EndElements
)");
  expect_error_mentions(file, {"no physical groups"});
}

TEST(GmshReaderErrors, MixedAndUnsupportedCellTypes) {
  TempDir dir;
  const std::string points = R"(1 0 0 0
2 1 0 0
3 1 1 0
4 0 1 0
5 0 0 1
6 1 0 1
7 1 1 1
8 0 1 1
9 3 0 0
10 4 0 0
11 3 1 0
12 3 0 1
)";
  const std::string nodes = "$Nodes\n12\n" + points + "$EndNodes\n";
  const auto mixed = dir / "mixed.msh";
  write_text(mixed, kMshHeader + nodes + R"($Elements
2
1 5 2 1 1 1 2 3 4 5 6 7 8
2 4 2 1 2 9 10 11 12
$EndElements
)");
  // Several cell types are split into tetrahedra (mesh/split_cells.hpp): the cube's 1 and the
  // tetrahedron's 1/6.
  const Mesh split = read_gmsh(mixed.string());
  EXPECT_EQ(split.cells.type, CellType::Tet4);
  EXPECT_EQ(split.split_from, "1 tetra, 1 hexahedron");
  EXPECT_NEAR(total_tet_volume(split), 1.0 + 1.0 / 6.0, 1e-14);

  const auto prism = dir / "prism.msh";  // a 6-node prism: three tetrahedra
  write_text(prism, kMshHeader + nodes + R"($Elements
1
1 6 2 1 1 1 2 4 5 6 8
$EndElements
)");
  const Mesh wedge = read_gmsh(prism.string());
  EXPECT_EQ(wedge.cells.size(), 3u);
  EXPECT_NEAR(total_tet_volume(wedge), 0.5, 1e-14);

  // A mesh of several cell types must be linear.
  const auto quadratic = dir / "quadratic_mixed.msh";
  write_text(quadratic, kMshHeader + "$Nodes\n18\n" + points + R"(13 3.5 0 0
14 3.5 0.5 0
15 3 0.5 0
16 3 0 0.5
17 3.5 0 0.5
18 3 0.5 0.5
$EndNodes
$Elements
2
1 5 2 1 1 1 2 3 4 5 6 7 8
2 11 2 1 1 9 10 11 12 13 14 15 16 18 17
$EndElements
)");
  expect_error_mentions(quadratic, {"several cell types", "linear cells", "Tet10"});

  // An 8-node (serendipity) quadrilateral is not a supported 2D domain.
  const auto quad8 = dir / "quad8.msh";
  write_text(quad8, kMshHeader + R"($Nodes
9
1 0 0 0
2 1 0 0
3 1 1 0
4 0 1 0
5 0.5 0 0
6 1 0.5 0
7 0.5 1 0
8 0 0.5 0
9 0.5 0.5 0
$EndNodes
$Elements
1
1 16 2 1 1 1 2 3 4 5 6 7 8
$EndElements
)");
  expect_error_mentions(quad8, {"unsupported", "Quadrilateral 8", "Tri3, Tri6, Quad4, Quad9", "triangle (5), quad (9)"});
}

TEST(GmshReaderErrors, CellInTwoRegions) {
  TempDir dir;
  // MSH 4.1 puts the entity in both groups; MSH 2.2 writes the cells twice, once per group.
  for (const Format fmt : {Format{4.1, false}, Format{2.2, false}}) {
  const auto file = generate(dir, fmt.version > 3 ? "tworegions41" : "tworegions22",
                             R"(SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Physical Volume("a", 1) = {1};
Physical Volume("b", 2) = {1};
Mesh.MeshSizeMax = 0.5;
)",
                             3, 1, fmt);
  expect_error_mentions(file, {"one physical volume only", "'a'", "'b'"});
  }
}

TEST(GmshReaderErrors, FacetOffTheDomain) {
  TempDir dir;
  const auto file = dir / "stray_facet.msh";
  write_text(file, kMshHeader + R"($Nodes
7
1 0 0 0
2 1 0 0
3 0 1 0
4 0 0 1
5 5 0 0
6 6 0 0
7 5 1 0
$EndNodes
$Elements
2
1 4 2 1 1 1 2 3 4
2 2 2 2 2 5 6 7
$EndElements
)");
  expect_error_mentions(file, {"belongs to no cell"});
}
