#include "fem/locate_point.hpp"

#include "fem/reference_element.hpp"
#include "mesh/cell_geometry.hpp"

namespace poroheart {

bool locate_point(const Mesh& mesh, const Eigen::Vector3d& x, std::size_t& cell, Eigen::VectorXd& N) {
  double best = 1e300;
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const Eigen::MatrixXd xc = cell_coordinates(mesh, c);
    const Eigen::Vector3d lo = xc.colwise().minCoeff(), hi = xc.colwise().maxCoeff();
    const double pad = 1e-6 * (hi - lo).norm();
    if ((x.array() < lo.array() - pad).any() || (x.array() > hi.array() + pad).any()) continue;
    Eigen::Vector3d xi;
    if (!reference_coordinates(mesh.cells.type, xc, x, xi)) continue;
    // Distance outside the reference cell (0 when inside).
    double outside = 0.0;
    for (double tol : {1e-10, 1e-8, 1e-6, 1e-4}) {
      if (inside_reference(mesh.cells.type, xi, tol)) break;
      outside = tol * 10;
    }
    if (outside < best) {
      best = outside;
      cell = c;
      N = shape_functions(mesh.cells.type, xi).N;
    }
    if (best == 0.0) break;
  }
  return best <= 1e-4;
}

}  // namespace poroheart
