#pragma once
// Laplace problems on the mesh for rule-based fibers (Bayer et al. 2012): -div grad phi = 0 with
// phi prescribed on some nodes, linear elements on the cells' corners (mid-edge nodes of
// quadratic cells take the mean of their edge), solved on the distributed mesh as one problem
// (PETSc CG + GAMG over comm), plus the node gradients of the solution.
#include <mpi.h>

#include <map>
#include <vector>

#include "mesh/mesh.hpp"
#include "models/tissue_model.hpp"

namespace poroheart {

// Values at the nodes of this part; `prescribed` maps node -> value (at least one node over all
// ranks; each rank names its own nodes). Collective.
std::vector<double> solve_laplace(const Mesh& mesh, const std::map<std::int64_t, double>& prescribed, MPI_Comm comm);

// Gradient at every node: the volume-weighted mean of the (constant, linear) cell gradients
// of the cells around it.
// Collective.
std::vector<Vec3> node_gradients(const Mesh& mesh, const std::vector<double>& phi, MPI_Comm comm);

}  // namespace poroheart
