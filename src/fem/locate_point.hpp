#pragma once
// Finding the cell that holds a reference point, on a mesh split over MPI ranks.
#include <mpi.h>

#include <Eigen/Dense>
#include <cstddef>
#include <utility>

#include "mesh/mesh.hpp"

namespace poroheart {

struct LocatedPoint {
  bool found = false;  // inside the mesh (on every rank)
  int rank = -1;       // the rank whose cell holds it (the lowest of those whose cells fit best)
  bool here = false;   // rank == this rank: cell and N are set
  std::size_t cell = 0;
  Eigen::VectorXd N;  // the cell's shape functions at the point
};

// Collective over comm: the cell among those the ranks assemble (mesh.cell_rank) that contains
// the reference point x, the best fit when x lies on faces that cells share.
LocatedPoint locate_point(const Mesh& mesh, const Eigen::Vector3d& x, MPI_Comm comm);

// In a uniform refinement (mesh/refine.hpp, `children` cells per coarse cell), the child of coarse
// cell `cell` that holds reference point x (the best fit on a face the children share), and its
// shape functions there.
std::pair<std::size_t, Eigen::VectorXd> child_holding(const Mesh& fine, int children, std::size_t cell,
                                                     const Eigen::Vector3d& x);

}  // namespace poroheart
