#pragma once
// Geometric validity of cells, shared by the mesh readers: every reader hands out meshes
// whose cells have a positive measure in VTK node order.
#include <Eigen/Dense>
#include <span>

#include "mesh/mesh.hpp"

namespace poroheart {

// Signed measure (volume in 3D, area in 2D) of a cell from its corners, and the largest
// extent of its corners' bounding box (to judge "near zero" relative to the cell's size).
struct CellMeasure {
  double measure = 0.0;
  double size = 0.0;
};
CellMeasure signed_measure(const Mesh& m, std::span<const std::int64_t> cell);

// Cells whose measure is not above 1e-10 size^dim (inverted, degenerate or NaN).
struct BadCells {
  std::size_t count = 0;
  std::size_t first = 0;
  double first_measure = 0.0;
};
BadCells find_bad_cells(const Mesh& m);

// The coordinates of cell i's nodes, one row per node.
Eigen::MatrixXd cell_coordinates(const Mesh& mesh, std::size_t i);

}  // namespace poroheart
