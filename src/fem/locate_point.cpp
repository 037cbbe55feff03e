#include "fem/locate_point.hpp"

#include "fem/reference_element.hpp"
#include "mesh/cell_geometry.hpp"

namespace poroheart {

LocatedPoint locate_point(const Mesh& mesh, const Eigen::Vector3d& x, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  LocatedPoint p;
  double best = 1e300;  // distance outside the reference cell (0 when inside)
  for (std::size_t c = 0; c < mesh.cells.size() && best > 0.0; ++c) {
    if (mesh.cell_rank[c] != rank) continue;
    const Eigen::MatrixXd xc = cell_coordinates(mesh, c);
    const Eigen::Vector3d lo = xc.colwise().minCoeff(), hi = xc.colwise().maxCoeff();
    const double pad = 1e-6 * (hi - lo).norm();
    if ((x.array() < lo.array() - pad).any() || (x.array() > hi.array() + pad).any()) continue;
    Eigen::Vector3d xi;
    if (!reference_coordinates(mesh.cells.type, xc, x, xi)) continue;
    double outside = 0.0;
    for (double tol : {1e-10, 1e-8, 1e-6, 1e-4}) {
      if (inside_reference(mesh.cells.type, xi, tol)) break;
      outside = tol * 10;
    }
    if (outside < best) {
      best = outside;
      p.cell = c;
      p.N = shape_functions(mesh.cells.type, xi).N;
    }
  }
  struct {
    double outside;
    int rank;
  } mine{best, rank}, winner{};
  MPI_Allreduce(&mine, &winner, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm);
  p.found = winner.outside <= 1e-4;
  p.rank = p.found ? winner.rank : -1;
  p.here = p.found && p.rank == rank;
  return p;
}

}  // namespace poroheart
