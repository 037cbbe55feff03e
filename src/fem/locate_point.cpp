#include "fem/locate_point.hpp"

#include "fem/reference_element.hpp"
#include "mesh/cell_geometry.hpp"

namespace poroheart {

namespace {

// How far reference point xi lies outside the reference cell (0 inside), to a tolerance ladder.
double outside_reference(CellType type, const Eigen::Vector3d& xi) {
  double outside = 0.0;
  for (double tol : {1e-10, 1e-8, 1e-6, 1e-4}) {
    if (inside_reference(type, xi, tol)) break;
    outside = tol * 10;
  }
  return outside;
}

}  // namespace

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
    const double outside = outside_reference(mesh.cells.type, xi);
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

std::pair<std::size_t, Eigen::VectorXd> child_holding(const Mesh& fine, int children, std::size_t cell,
                                                     const Eigen::Vector3d& x) {
  std::pair<std::size_t, Eigen::VectorXd> best{cell * static_cast<std::size_t>(children), Eigen::VectorXd()};
  double best_outside = 1e300;
  for (int k = 0; k < children && best_outside > 0.0; ++k) {
    const std::size_t c = cell * static_cast<std::size_t>(children) + static_cast<std::size_t>(k);
    Eigen::Vector3d xi;
    if (!reference_coordinates(fine.cells.type, cell_coordinates(fine, c), x, xi)) continue;
    const double outside = outside_reference(fine.cells.type, xi);
    if (outside < best_outside) {
      best_outside = outside;
      best = {c, shape_functions(fine.cells.type, xi).N};
    }
  }
  return best;
}

}  // namespace poroheart
