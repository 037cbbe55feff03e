#include "fem/dof_layout.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace poroheart {

namespace {

DofLayout build_layout(const Mesh& mesh, const Topology& topo, int ncomp, bool with_pressure, MPI_Comm comm) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  DofLayout d;
  d.comm = comm;
  d.rank = rank;
  d.ranks = ranks;
  d.ncomp = ncomp;
  d.has_pressure = with_pressure;
  if (mesh.cell_rank.size() != mesh.cells.size())
    throw std::logic_error("build_dof_layout: the mesh is not partitioned (partition_mesh)");
  const std::size_t n_nodes = mesh.X.size();
  d.node_owner = mesh.node_owner;

  std::vector<char> is_p_node(n_nodes, 0);
  if (with_pressure) {
    const int nc = corner_count(mesh.cells.type);
    for (std::size_t i = 0; i < mesh.cells.size(); ++i) {
      const auto c = mesh.cells.cell(i);
      for (int a = 0; a < nc; ++a) is_p_node[c[a]] = 1;
    }
  }

  d.u_dof.assign(n_nodes, -1);
  d.p_dof.assign(n_nodes, -1);
  d.rank_start.assign(ranks + 1, 0);
  std::vector<std::vector<std::int64_t>> owned(ranks);
  for (std::size_t n = 0; n < n_nodes; ++n)
    if (d.node_owner[n] < ranks) owned[d.node_owner[n]].push_back(static_cast<std::int64_t>(n));
  PetscInt next = 0;
  for (int r = 0; r < ranks; ++r) {
    d.rank_start[r] = next;
    for (auto n : owned[r]) {
      d.u_dof[n] = next;
      next += d.ncomp;
      d.n_u_global += d.ncomp;
    }
    for (auto n : owned[r])
      if (is_p_node[n]) {
        d.p_dof[n] = next++;
        ++d.n_p_global;
      }
  }
  d.rank_start[ranks] = next;
  d.n_global = next;
  d.first_owned = d.rank_start[rank];
  d.n_owned = d.rank_start[rank + 1] - d.first_owned;

  for (std::size_t i = 0; i < mesh.cells.size(); ++i)
    if (mesh.cell_rank[i] == rank) d.my_cells.push_back(i);
  for (std::size_t k = 0; k < mesh.facets.size(); ++k)
    if (mesh.cell_rank[topo.facet_cell[k]] == rank) d.my_facets.push_back(k);

  std::set<PetscInt> ghost_set;
  for (auto i : d.my_cells)
    for (auto n : mesh.cells.cell(i)) {
      if (d.node_owner[n] == rank) continue;
      for (int k = 0; k < d.ncomp; ++k) ghost_set.insert(d.u_dof[n] + k);
      if (d.p_dof[n] >= 0) ghost_set.insert(d.p_dof[n]);
    }
  d.ghosts.assign(ghost_set.begin(), ghost_set.end());
  d.local_of_global.assign(d.n_global, -1);
  for (PetscInt g = 0; g < d.n_owned; ++g) d.local_of_global[d.first_owned + g] = g;
  for (std::size_t k = 0; k < d.ghosts.size(); ++k)
    d.local_of_global[d.ghosts[k]] = d.n_owned + static_cast<PetscInt>(k);
  return d;
}

}  // namespace

DofLayout build_dof_layout(const Mesh& mesh, const Topology& topo, bool with_pressure, MPI_Comm comm) {
  return build_layout(mesh, topo, mesh.dim, with_pressure, comm);
}

DofLayout build_scalar_layout(const Mesh& mesh, const Topology& topo, MPI_Comm comm) {
  return build_layout(mesh, topo, 0, true, comm);
}

void count_nonzeros(const Mesh& mesh, const Topology& topo, const DofLayout& d, std::vector<PetscInt>& d_nnz,
                    std::vector<PetscInt>& o_nnz) {
  d_nnz.assign(d.n_owned, 0);
  o_nnz.assign(d.n_owned, 0);
  const PetscInt lo = d.first_owned;
  std::vector<std::int64_t> neighbours;
  for (std::size_t n = 0; n < mesh.X.size(); ++n) {
    if (d.node_owner[n] != d.rank) continue;
    neighbours.clear();
    for (auto k = topo.node_cell_offsets[n]; k < topo.node_cell_offsets[n + 1]; ++k)
      for (auto m : mesh.cells.cell(topo.node_cells[k])) neighbours.push_back(m);
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    PetscInt in = 0, out = 0;
    for (auto m : neighbours) {
      const PetscInt cols = d.ncomp + (d.p_dof[m] >= 0 ? 1 : 0);
      const bool mine = d.node_owner[m] == d.rank;
      (mine ? in : out) += cols;
    }
    for (int k = 0; k < d.ncomp; ++k) {
      d_nnz[d.u_dof[n] + k - lo] = in;
      o_nnz[d.u_dof[n] + k - lo] = out;
    }
    if (d.p_dof[n] >= 0) {
      d_nnz[d.p_dof[n] - lo] = in;
      o_nnz[d.p_dof[n] - lo] = out;
    }
  }
}

}  // namespace poroheart
