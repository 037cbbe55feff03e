#include "fibers/refined_fibers.hpp"

namespace poroheart {

FiberField refined_fibers(const FiberField& field, const Mesh& coarse, const Refinement& r) {
  FiberField out = field;
  if (field.location == FiberField::Location::Cell) {
    out.frames.clear();
    for (const FiberFrame& fr : field.frames) out.frames.insert(out.frames.end(), static_cast<std::size_t>(r.children), fr);
  } else if (field.location == FiberField::Location::Node) {
    for (const auto& n : r.new_nodes) {
      Eigen::VectorXd N = Eigen::VectorXd::Zero(nodes_per_cell(coarse.cells.type));
      Vec3 X = Vec3::Zero();
      const auto cell = coarse.cells.cell(n.cell);
      for (int k = 0; k < n.count; ++k) {
        N(n.corners[k]) = 1.0 / n.count;
        X += coarse.X[cell[n.corners[k]]] / n.count;
      }
      out.frames.push_back(frame_at(field, coarse, n.cell, N, X));
    }
  }
  return out;
}

}  // namespace poroheart
