// cavity_volume: the volume a wall surface encloses in the current configuration (mm^3),
//   V = -1/3 int_S (x - c).n da
// over the deformed wall S (n: the wall's outward normal, which points into the cavity), c the
// centre of the surface's open rim: the flat lid closing the rim adds (x - c).n = 0 while the rim
// stays planar.
#include <algorithm>
#include <map>

#include "fem/reference_element.hpp"
#include "output/probe.hpp"
#include "output/probes/register.hpp"

namespace poroheart {
namespace {

// Nodes on the open rim of a surface: corners of edges that belong to one facet only.
std::vector<std::int64_t> rim_nodes(const Mesh& mesh, int tag) {
  std::map<std::pair<std::int64_t, std::int64_t>, int> edge_count;
  const int nc = corner_count(mesh.facets.type);
  for (std::size_t k = 0; k < mesh.facets.size(); ++k) {
    if (mesh.facets.tags[k] != tag) continue;
    const auto f = mesh.facets.cell(k);
    for (int a = 0; a < nc; ++a) {
      auto e = std::minmax(f[a], f[(a + 1) % nc]);
      ++edge_count[{e.first, e.second}];
    }
  }
  std::vector<std::int64_t> nodes;
  for (const auto& [e, count] : edge_count)
    if (count == 1) nodes.insert(nodes.end(), {e.first, e.second});
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

class CavityVolume : public Probe {
 public:
  explicit CavityVolume(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.mechanics, block, "mechanics (a materials block)");
    tag_ = read_probe_surface(block, scene.mesh);
    rim_ = rim_nodes(scene.mesh, tag_);
  }
  std::vector<double> evaluate(const ProbeInputs& in, double) const override {
    const Mesh& mesh = in.mesh;
    const DofLayout& d = in.problem->dofs();
    auto position = [&](std::int64_t n) {
      Vec3 x = mesh.X[n];
      for (int k = 0; k < d.ncomp; ++k) x[k] += (*in.U)[d.u_dof[n] + k];
      return x;
    };
    Vec3 centre = Vec3::Zero();
    for (auto n : rim_) centre += position(n);
    if (!rim_.empty()) centre /= static_cast<double>(rim_.size());
    const Tabulation& tab = tabulate(mesh.facets.type, 4);
    double volume = 0.0;
    for (std::size_t k = 0; k < mesh.facets.size(); ++k) {
      if (mesh.facets.tags[k] != tag_) continue;
      const auto f = mesh.facets.cell(k);
      Eigen::Matrix<double, Eigen::Dynamic, 3> x(f.size(), 3);
      for (std::size_t a = 0; a < f.size(); ++a) x.row(a) = (position(f[a]) - centre).transpose();
      for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
        const Vec3 xq = x.transpose() * tab.N[q];
        const Vec3 a1 = x.transpose() * tab.dN[q].col(0), a2 = x.transpose() * tab.dN[q].col(1);
        volume -= tab.rule->weights[q] * xq.dot(a1.cross(a2)) / 3.0;
      }
    }
    return {volume};
  }

 private:
  int tag_ = -1;
  std::vector<std::int64_t> rim_;
};

}  // namespace

void register_cavity_volume(Registry<Probe>& r) {
  r.add<CavityVolume>("cavity_volume", "volume enclosed by a wall surface and the lid of its open rim (mm^3)", {},
                      {{"surface", "the cavity's wall (e.g. the endocardium), a named surface of the mesh"}});
}

}  // namespace poroheart
