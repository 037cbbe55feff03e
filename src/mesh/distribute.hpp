#pragma once
// A mesh split over the MPI ranks: rank 0 reads the whole mesh, PTScotch splits its cells
// (mesh/partition.hpp), and each rank receives its part; after that no rank holds the whole mesh.
//
// A rank's part holds the cells it assembles and, around every node it owns, the cells of other
// ranks too (one layer of overlap), so that each owned node sees all of its cells (matrix rows,
// boundary facets, node averages are complete where they are owned). Nodes and cells are
// numbered locally in the order of their ids in the file; with one rank the part is the mesh.
#include <mpi.h>

#include "mesh/mesh.hpp"

namespace poroheart {

// Collective over comm. On entry rank 0 holds the whole mesh (read from its file) and the other
// ranks an empty Mesh; on exit every rank holds its part, with the fields of Mesh that say how it
// sits in the whole (global ids, owners). InputError on every rank if the mesh has fewer cells
// than ranks.
void distribute_mesh(Mesh& mesh, MPI_Comm comm);

}  // namespace poroheart
