#pragma once
// Splits the cells of a mesh over the MPI ranks of comm with PETSc's graph partitioner (PTScotch
// by default; `-petscpartitioner_type` picks another) on the cells' dual graph: two cells are
// neighbours when they share a face (3D) or an edge (2D). Rank 0 builds the graph and the
// partitioner runs on all ranks; every rank gets the same answer.
#include <mpi.h>

#include "mesh/mesh.hpp"

namespace poroheart {

// Sets mesh.cell_rank (the rank assembling each cell) and mesh.node_owner (the lowest rank among
// the cells around each node). Collective over comm; InputError on every rank if some rank would
// get no cells (more ranks than the mesh can be split into).
void partition_mesh(Mesh& mesh, MPI_Comm comm);

// Face neighbours of every cell as a graph in CSR form (offsets, neighbours), for partitioners.
void cell_dual_graph(const Mesh& mesh, std::vector<std::int64_t>& offsets, std::vector<std::int64_t>& neighbours);

}  // namespace poroheart
