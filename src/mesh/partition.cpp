#include "mesh/partition.hpp"

#include <petscpartitioner.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>

#include "core/collectively.hpp"
#include "core/petsc_error.hpp"
#include "core/petsc_handle.hpp"

namespace poroheart {

void cell_dual_graph(const Mesh& mesh, std::vector<std::int64_t>& offsets, std::vector<std::int64_t>& neighbours) {
  // Every face of every cell as (its sorted corners, padded with a last id; the cell); after sorting,
  // equal corners side by side are a face two cells share.
  using Face = std::array<std::int64_t, 5>;
  const auto& faces = cell_faces(mesh.cells.type);
  std::vector<Face> all;
  all.reserve(mesh.cells.size() * faces.size());
  for (std::size_t i = 0; i < mesh.cells.size(); ++i) {
    const auto c = mesh.cells.cell(i);
    for (const auto& f : faces) {
      constexpr std::int64_t pad = std::numeric_limits<std::int64_t>::max();
      Face face{pad, pad, pad, pad, static_cast<std::int64_t>(i)};
      for (std::size_t a = 0; a < f.size(); ++a) face[a] = c[f[a]];
      std::sort(face.begin(), face.begin() + 4);
      all.push_back(face);
    }
  }
  std::sort(all.begin(), all.end());
  auto same_face = [](const Face& a, const Face& b) { return std::equal(a.begin(), a.begin() + 4, b.begin()); };
  std::vector<std::pair<std::int64_t, std::int64_t>> edges;
  for (std::size_t k = 0; k + 1 < all.size(); ++k)
    if (same_face(all[k], all[k + 1])) {
      edges.emplace_back(all[k][4], all[k + 1][4]);
      edges.emplace_back(all[k + 1][4], all[k][4]);
    }
  std::sort(edges.begin(), edges.end());
  offsets.assign(mesh.cells.size() + 1, 0);
  neighbours.resize(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    ++offsets[edges[k].first + 1];
    neighbours[k] = edges[k].second;
  }
  for (std::size_t i = 0; i < mesh.cells.size(); ++i) offsets[i + 1] += offsets[i];
}

std::vector<int> partition_cells(const Mesh& mesh, MPI_Comm comm) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const std::size_t n_cells = rank == 0 ? mesh.cells.size() : 0;
  std::vector<int> cell_rank(n_cells, 0);
  if (ranks == 1) return cell_rank;
  std::vector<PetscInt> start(1, 0), adjacency;
  if (rank == 0) {  // the whole graph on rank 0, none elsewhere
    std::vector<std::int64_t> offsets, neighbours;
    cell_dual_graph(mesh, offsets, neighbours);
    start.assign(offsets.begin(), offsets.end());
    adjacency.assign(neighbours.begin(), neighbours.end());
  }
  // Scotch maps the graph with threads, whose timing changes the split from run to run; one
  // thread splits a mesh the same way every time (a restart needs the same partition).
  setenv("SCOTCH_PTHREAD_NUMBER", "1", 1);
  PetscHandle<PetscPartitioner> part;
  PH_PETSC(PetscPartitionerCreate(comm, part.out()));
  PH_PETSC(PetscPartitionerSetType(part, PETSCPARTITIONERPTSCOTCH));
  PH_PETSC(PetscPartitionerSetFromOptions(part));
  PetscHandle<PetscSection> parts;
  PH_PETSC(PetscSectionCreate(comm, parts.out()));
  PetscHandle<IS> cells;
  PH_PETSC(PetscPartitionerPartition(part, ranks, static_cast<PetscInt>(n_cells), start.data(), adjacency.data(),
                                     nullptr, nullptr, parts, cells.out()));
  int empty = -1;
  if (rank == 0) {
    const PetscInt* ids;
    PH_PETSC(ISGetIndices(cells, &ids));
    for (int r = 0; r < ranks; ++r) {
      PetscInt count, offset;
      PH_PETSC(PetscSectionGetDof(parts, r, &count));
      PH_PETSC(PetscSectionGetOffset(parts, r, &offset));
      if (count == 0 && empty < 0) empty = r;
      for (PetscInt k = offset; k < offset + count; ++k) cell_rank[ids[k]] = r;
    }
    PH_PETSC(ISRestoreIndices(cells, &ids));
  }
  collectively(comm, [&] {
    if (rank == 0 && empty >= 0)
      throw InputError(mesh.source + ": the mesh has " + std::to_string(n_cells) +
                       (n_cells == 1 ? " cell" : " cells") + ", too few to split over " + std::to_string(ranks) +
                       " MPI ranks (rank " + std::to_string(empty) +
                       " would get none); run on fewer ranks or use a finer mesh");
  });
  return cell_rank;
}

}  // namespace poroheart
