#pragma once
#include <Eigen/Dense>
#include <cstddef>

#include "mesh/mesh.hpp"

namespace poroheart {

// The cell of `mesh` that contains the reference point x, and the shape function values there
// (the best fit when x lies on faces shared by cells); false if x is outside the mesh.
bool locate_point(const Mesh& mesh, const Eigen::Vector3d& x, std::size_t& cell, Eigen::VectorXd& N);

}  // namespace poroheart
