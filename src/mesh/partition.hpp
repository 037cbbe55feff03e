#pragma once
// Splits the cells of a mesh over the MPI ranks of comm with PETSc's graph partitioner (PTScotch
// by default; `-petscpartitioner_type` picks another) on the cells' dual graph: two cells are
// neighbours when they share a face (3D) or an edge (2D).
#include <mpi.h>

#include "mesh/mesh.hpp"

namespace poroheart {

// Rank 0 (which holds the whole mesh): the rank each cell goes to; empty on the other ranks.
// Collective over comm; InputError on every rank if some rank would get no cells (more ranks
// than the mesh can be split into).
std::vector<int> partition_cells(const Mesh& mesh, MPI_Comm comm);

// Face neighbours of every cell as a graph in CSR form (offsets, neighbours), for partitioners.
void cell_dual_graph(const Mesh& mesh, std::vector<std::int64_t>& offsets, std::vector<std::int64_t>& neighbours);

}  // namespace poroheart
