#pragma once
// Splits the cells of a mesh over MPI ranks by recursive coordinate bisection of their
// centroids (each cut halves the cells along the longest extent of the part).
#include <vector>

#include "mesh/mesh.hpp"

namespace poroheart {

std::vector<int> partition_cells(const Mesh& mesh, int parts);

}  // namespace poroheart
