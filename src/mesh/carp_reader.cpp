#include "mesh/carp_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "mesh/cell_geometry.hpp"

namespace poroheart {
namespace {

// A text file read line by line, each error naming the file and the line.
class LineReader {
 public:
  explicit LineReader(const std::filesystem::path& file) : file_(file.string()), in_(file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw InputError(file_ + ": file not found");
    if (!in_) throw InputError(file_ + ": cannot open the file");
  }
  // The next line as a stream of its tokens; InputError (what was expected) at the end of file.
  std::istringstream next(const std::string& expected) {
    std::string line;
    if (!std::getline(in_, line)) fail(line_ + 1, "the file ends where " + expected + " was expected");
    ++line_;
    return std::istringstream(line);
  }
  [[noreturn]] void fail(int line, const std::string& what) const { throw InputError(at_location(file_, line, what)); }
  int line() const { return line_; }

  // The count on the first line (a non-negative integer; anything after it is ignored).
  std::size_t count(const std::string& what) {
    auto s = next("the number of " + what);
    long long n = -1;
    if (!(s >> n) || n < 0) fail(line_, "expected the number of " + what + " on the first line");
    return static_cast<std::size_t>(n);
  }

 private:
  std::string file_;
  std::ifstream in_;
  int line_ = 0;
};

std::int64_t read_index(std::istringstream& s, const LineReader& r, std::size_t points, const std::string& what) {
  long long i = -1;
  if (!(s >> i)) r.fail(r.line(), "expected " + what);
  if (i < 0 || static_cast<std::size_t>(i) >= points)
    r.fail(r.line(), "point index " + std::to_string(i) + " out of range: the .pts file has " +
                         std::to_string(points) + " points (0-based)");
  return i;
}

void read_points(const std::filesystem::path& file, Mesh& mesh) {
  LineReader r(file);
  const std::size_t n = r.count("points");
  mesh.X.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    auto s = r.next("point " + std::to_string(p) + " of " + std::to_string(n));
    Eigen::Vector3d x;
    if (!(s >> x.x() >> x.y() >> x.z())) r.fail(r.line(), "expected three coordinates 'x y z'");
    if (!x.allFinite()) r.fail(r.line(), "a coordinate is not a finite number");
    mesh.X[p] = x;
  }
}

void read_elements(const std::filesystem::path& file, Mesh& mesh) {
  LineReader r(file);
  const std::size_t n = r.count("elements");
  mesh.cells.type = CellType::Tet4;
  mesh.cells.nodes.reserve(4 * n);
  mesh.cells.tags.reserve(n);
  std::set<int> tags;
  for (std::size_t e = 0; e < n; ++e) {
    auto s = r.next("element " + std::to_string(e) + " of " + std::to_string(n));
    std::string type;
    s >> type;
    if (type != "Tt")
      r.fail(r.line(), "element type '" + type + "': only tetrahedra (Tt) are read from openCARP meshes so far");
    for (int a = 0; a < 4; ++a) mesh.cells.nodes.push_back(read_index(s, r, mesh.X.size(), "four point indices"));
    int tag = 0;
    if (!(s >> tag)) {
      if (!s.eof()) r.fail(r.line(), "the region tag after the four point indices is not an integer");
      tag = 0;
    }
    mesh.cells.tags.push_back(tag);
    tags.insert(tag);
  }
  for (int t : tags) mesh.region_names["tag" + std::to_string(t)] = t;
}

void read_surface(const std::string& name, const std::filesystem::path& file, int tag, Mesh& mesh) {
  LineReader r(file);
  const std::size_t n = r.count("faces");
  for (std::size_t f = 0; f < n; ++f) {
    auto s = r.next("face " + std::to_string(f) + " of " + std::to_string(n));
    std::string type;
    s >> type;
    if (type != "Tr") r.fail(r.line(), "face type '" + type + "': a surface of a tetrahedral mesh is made of triangles (Tr)");
    for (int a = 0; a < 3; ++a) mesh.facets.nodes.push_back(read_index(s, r, mesh.X.size(), "three point indices"));
    mesh.facets.tags.push_back(tag);
  }
  mesh.surface_names[name] = tag;
}

// The boundary faces of the tetrahedra (those of one cell only), outward for positively oriented
// cells; each with its three point indices sorted, for look-ups.
std::vector<std::array<std::int64_t, 3>> boundary_faces(const Mesh& mesh) {
  static constexpr int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  std::map<std::array<std::int64_t, 3>, std::pair<int, std::array<std::int64_t, 3>>> count;
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const auto cell = mesh.cells.cell(c);
    for (const auto& f : kFaces) {
      const std::array<std::int64_t, 3> face = {cell[f[0]], cell[f[1]], cell[f[2]]};
      auto key = face;
      std::sort(key.begin(), key.end());
      auto& entry = count[key];
      entry.first += 1;
      entry.second = face;
    }
  }
  std::vector<std::array<std::int64_t, 3>> out;
  for (const auto& [key, entry] : count)
    if (entry.first == 1) out.push_back(entry.second);
  return out;
}

// A .vtx node set as a surface: the boundary faces whose three points are all in the set.
void read_vertex_set(const std::string& name, const std::filesystem::path& file, int tag,
                     const std::vector<std::array<std::int64_t, 3>>& faces, Mesh& mesh) {
  LineReader r(file);
  const std::size_t n = r.count("points");
  auto kind = r.next("'intra' or 'extra'");
  std::string word;
  kind >> word;
  if (word != "intra" && word != "extra") r.fail(r.line(), "expected 'intra' or 'extra' on the second line, found '" + word + "'");
  std::vector<char> in_set(mesh.X.size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    auto s = r.next("point " + std::to_string(i) + " of " + std::to_string(n));
    in_set[static_cast<std::size_t>(read_index(s, r, mesh.X.size(), "a point index"))] = 1;
  }
  std::size_t found = 0;
  for (const auto& f : faces)
    if (in_set[f[0]] && in_set[f[1]] && in_set[f[2]]) {
      mesh.facets.nodes.insert(mesh.facets.nodes.end(), f.begin(), f.end());
      mesh.facets.tags.push_back(tag);
      ++found;
    }
  if (found == 0)
    throw InputError(file.string() + ": no boundary face of the mesh has all three of its points in this set of " +
                     std::to_string(n) + " points; a .vtx surface needs the points of whole boundary faces");
  mesh.surface_names[name] = tag;
}

}  // namespace

Mesh read_carp_mesh(const std::filesystem::path& pts, const NamedSurfaceFiles& surfaces) {
  Mesh mesh;
  mesh.source = pts.string();
  read_points(pts, mesh);
  std::filesystem::path elem = pts;
  elem.replace_extension(".elem");
  read_elements(elem, mesh);
  mesh.facets.type = CellType::Tri3;

  // openCARP does not fix the orientation of a tetrahedron: turn the negative ones.
  for (std::size_t c = 0; c < mesh.cells.size(); ++c)
    if (signed_measure(mesh, mesh.cells.cell(c)).measure < 0.0) std::swap(mesh.cells.nodes[4 * c + 1], mesh.cells.nodes[4 * c + 2]);
  int tag = 1;
  std::vector<std::array<std::int64_t, 3>> faces;
  for (const auto& [name, file] : surfaces) {
    if (file.extension() != ".vtx") {
      read_surface(name, file, tag++, mesh);
      continue;
    }
    if (faces.empty()) faces = boundary_faces(mesh);
    read_vertex_set(name, file, tag++, faces, mesh);
  }
  const BadCells bad = find_bad_cells(mesh);
  if (bad.count > 0)
    throw InputError(at_location(elem.string(), static_cast<int>(bad.first) + 2,
                                 std::to_string(bad.count) + " tetrahedra are degenerate (zero volume); the first is "
                                 "element " + std::to_string(bad.first)));
  return mesh;
}

}  // namespace poroheart
