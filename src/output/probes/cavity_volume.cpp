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

// Rank 0: the values of every rank, concatenated (empty elsewhere). Collective.
std::vector<std::int64_t> gather_on_zero(const std::vector<std::int64_t>& mine, MPI_Comm comm) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(ranks), offsets(ranks + 1, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  for (int r = 0; r < ranks; ++r) offsets[r + 1] = offsets[r] + counts[r];
  std::vector<std::int64_t> all(rank == 0 ? offsets[ranks] : 0);
  MPI_Gatherv(mine.data(), n, MPI_INT64_T, all.data(), counts.data(), offsets.data(), MPI_INT64_T, 0, comm);
  return all;
}

// The corners of the edges (pairs of node ids) that occur once, sorted.
std::vector<std::int64_t> rim_of(const std::vector<std::int64_t>& edge_pairs) {
  std::map<std::pair<std::int64_t, std::int64_t>, int> count;
  for (std::size_t k = 0; k + 1 < edge_pairs.size(); k += 2) ++count[{edge_pairs[k], edge_pairs[k + 1]}];
  std::vector<std::int64_t> nodes;
  for (const auto& [e, c] : count)
    if (c == 1) nodes.insert(nodes.end(), {e.first, e.second});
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
  }
  // The rim: the corners of the surface's edges that belong to one facet only. Each rank lists
  // the edges of the facets it assembles (by the nodes' global ids); rank 0 counts them, once.
  void bind(const ProbeInputs& in) override {
    const Mesh& mesh = in.mesh;
    const int nc = corner_count(mesh.facets.type);
    std::vector<std::int64_t> edges;
    for (auto k : in.problem->dofs().my_facets) {
      if (mesh.facets.tags[k] != tag_) continue;
      const auto f = mesh.facets.cell(k);
      for (int a = 0; a < nc; ++a) {
        const auto e = std::minmax(mesh.global_node[f[a]], mesh.global_node[f[(a + 1) % nc]]);
        edges.insert(edges.end(), {e.first, e.second});
      }
    }
    std::vector<std::int64_t> rim = rim_of(gather_on_zero(edges, in.comm));
    long long count = static_cast<long long>(rim.size());
    MPI_Bcast(&count, 1, MPI_LONG_LONG, 0, in.comm);
    rim.resize(static_cast<std::size_t>(count));
    MPI_Bcast(rim.data(), static_cast<int>(count), MPI_INT64_T, 0, in.comm);
    rim_count_ = static_cast<double>(count);
    for (std::size_t n = 0; n < mesh.X.size(); ++n)
      if (in.owns(static_cast<std::int64_t>(n)) && std::binary_search(rim.begin(), rim.end(), mesh.global_node[n]))
        rim_.push_back(static_cast<std::int64_t>(n));
  }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    const Mesh& mesh = in.mesh;
    const DofLayout& d = in.problem->dofs();
    auto position = [&](std::int64_t n) {
      Vec3 x = mesh.X[n];
      for (int k = 0; k < d.ncomp; ++k) x[k] += (*in.u)(d.u_dof[n] + k);
      return x;
    };
    Vec3 centre = Vec3::Zero();
    for (auto n : rim_) centre += position(n);
    centre = in.sum(centre);
    if (rim_count_ > 0) centre /= rim_count_;
    const Tabulation& tab = tabulate(mesh.facets.type, 4);
    double volume = 0.0;
    for (auto k : d.my_facets) {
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
    return {in.sum(volume)};
  }

 private:
  int tag_ = -1;
  std::vector<std::int64_t> rim_;  // the rim's nodes this rank owns
  double rim_count_ = 0;           // the rim's nodes on all ranks
};

}  // namespace

void register_cavity_volume(Registry<Probe>& r) {
  r.add<CavityVolume>("cavity_volume", "volume enclosed by a wall surface and the lid of its open rim (mm^3)", {},
                      {{"surface", "the cavity's wall (e.g. the endocardium), a named surface of the mesh"}});
}

}  // namespace poroheart
