#include "fibers/pull_back.hpp"

#include "fem/reference_element.hpp"

namespace poroheart {
namespace {

// F = Grad_X x_img at the centre of cell c (the identity out of the plane of a 2D mesh), and the
// cell's reference volume (area) from the Jacobian there.
Eigen::Matrix3d centre_gradient(const Mesh& mesh, const std::vector<Eigen::Vector3d>& imaged, std::size_t c,
                                double* volume = nullptr) {
  const CellType type = mesh.cells.type;
  const auto ref = reference_nodes(type);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int a = 0; a < corner_count(type); ++a) centre += ref[static_cast<std::size_t>(a)] / corner_count(type);
  const ShapeValues sv = shape_functions(type, centre);
  const int dim = cell_dimension(type);
  Eigen::MatrixXd dX = Eigen::MatrixXd::Zero(dim, dim), dx = Eigen::MatrixXd::Zero(dim, dim);  // d(X, x)/d xi
  const auto cell = mesh.cells.cell(c);
  for (std::size_t a = 0; a < cell.size(); ++a) {
    dX += mesh.X[cell[a]].head(dim) * sv.dN.row(static_cast<Eigen::Index>(a));
    dx += imaged[cell[a]].head(dim) * sv.dN.row(static_cast<Eigen::Index>(a));
  }
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F.topLeftCorner(dim, dim) = dx * dX.inverse();
  if (volume) *volume = std::abs(dX.determinant());
  return F;
}

FiberFrame pulled_back(const Eigen::Matrix3d& F, const FiberFrame& fr) {
  const Eigen::PartialPivLU<Eigen::Matrix3d> lu(F);
  return orthonormal_frame(lu.solve(fr.f), lu.solve(fr.s));
}

}  // namespace

FiberField pulled_back_fibers(const FiberField& field, const Mesh& reference, const std::vector<Eigen::Vector3d>& imaged,
                              const NodeExchange& nodes) {
  FiberField out = field;
  if (field.location == FiberField::Location::Cell) {
    for (std::size_t c = 0; c < reference.cells.size(); ++c)
      out.frames[c] = pulled_back(centre_gradient(reference, imaged, c), field.frames[c]);
  } else if (field.location == FiberField::Location::Node) {
    // The mean F over each node's cells, weighted by their volumes: complete at the nodes this
    // rank owns (all their cells are in its part); the owners' frames then go to the copies.
    std::vector<Eigen::Matrix3d> F(reference.X.size(), Eigen::Matrix3d::Zero());
    std::vector<double> weight(reference.X.size(), 0.0);
    for (std::size_t c = 0; c < reference.cells.size(); ++c) {
      double v = 0.0;
      const Eigen::Matrix3d Fc = centre_gradient(reference, imaged, c, &v);
      for (auto n : reference.cells.cell(c)) {
        F[n] += v * Fc;
        weight[n] += v;
      }
    }
    std::vector<double> fs(6 * reference.X.size(), 0.0);
    for (std::size_t n = 0; n < reference.X.size(); ++n) {
      if (weight[n] == 0.0) continue;
      const FiberFrame fr = pulled_back(F[n] / weight[n], field.frames[n]);
      for (int k = 0; k < 3; ++k) {
        fs[6 * n + k] = fr.f(k);
        fs[6 * n + 3 + k] = fr.s(k);
      }
    }
    nodes.to_copies(fs, 6);
    for (std::size_t n = 0; n < reference.X.size(); ++n)
      out.frames[n] = orthonormal_frame(Eigen::Vector3d(fs[6 * n], fs[6 * n + 1], fs[6 * n + 2]),
                                        Eigen::Vector3d(fs[6 * n + 3], fs[6 * n + 4], fs[6 * n + 5]));
  }
  return out;
}

}  // namespace poroheart
