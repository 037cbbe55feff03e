#pragma once
// Lagrange reference elements: shape functions, reference nodes, tabulation on quadrature
// rules and the inverse map used to locate points.
// Reference cells are those of fem/quadrature.hpp: Line [0,1], Tri/Tet unit simplices,
// Quad [-1,1]^2, Hex [-1,1]^3. Node order is VTK's (see mesh/mesh.hpp).
#include <Eigen/Core>
#include <vector>

#include "fem/quadrature.hpp"
#include "mesh/mesh.hpp"

namespace poroheart {

// Shape functions of the Lagrange element of `type` at reference point xi: N (n) and dN/dxi
// (n x dim, dim = cell_dimension(type)).
struct ShapeValues {
  Eigen::VectorXd N;
  Eigen::MatrixXd dN;
};
// N must have nodes_per_cell(type) entries and dN must be nodes_per_cell(type) x
// cell_dimension(type) (throws std::invalid_argument otherwise). Coordinates of xi beyond the cell
// dimension are ignored.
void shape_functions(CellType type, const Eigen::Vector3d& xi, Eigen::Ref<Eigen::VectorXd> N,
                     Eigen::Ref<Eigen::MatrixXd> dN);
ShapeValues shape_functions(CellType type, const Eigen::Vector3d& xi);

// Reference coordinates of the nodes (VTK order), for tests and for locating points.
std::vector<Eigen::Vector3d> reference_nodes(CellType type);

// Tabulated N and dN/dxi at every point of quadrature(type, degree), computed once per
// (type, degree) (thread-safe) and kept for the program: the hot path of assembly reads these.
struct Tabulation {
  const QuadratureRule* rule = nullptr;
  std::vector<Eigen::VectorXd> N;   // one per quadrature point
  std::vector<Eigen::MatrixXd> dN;  // one per quadrature point, n x dim
};
const Tabulation& tabulate(CellType type, int degree);

// Inverse map for point location: node_x holds the element node coordinates as rows
// (nodes_per_cell(type) x 3), x a physical point. Finds xi with x(xi) = x by (Gauss–)Newton with
// backtracking, from the reference centroid; works for straight and curved (Tet10, Tri6, Line3,
// distorted Hex8) cells. Meant for cells whose dimension equals the space dimension (for 2D
// meshes z = 0). Returns false if Newton does not converge or the Jacobian is singular; on
// success xi holds the reference coordinates (possibly outside the reference cell: see
// inside_reference). Coordinates of xi beyond the cell dimension are set to 0.
bool reference_coordinates(CellType type, const Eigen::MatrixXd& node_x, const Eigen::Vector3d& x,
                           Eigen::Vector3d& xi);
// Whether xi lies in the reference cell of `type`, with tolerance tol (in reference units).
bool inside_reference(CellType type, const Eigen::Vector3d& xi, double tol);

}  // namespace poroheart
