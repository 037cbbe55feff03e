#pragma once
// Quadrature rules on the reference cells.
//   Line: [0,1]                       measure 1
//   Tri:  (0,0) (1,0) (0,1)           measure 1/2
//   Quad: [-1,1]^2                    measure 4
//   Tet:  (0,0,0) (1,0,0) (0,1,0) (0,0,1)   measure 1/6
//   Hex:  [-1,1]^3                    measure 8
// Points are given in reference coordinates, unused coordinates are 0. All weights are positive.
#include <Eigen/Core>
#include <vector>

#include "mesh/mesh.hpp"

namespace poroheart {

struct QuadratureRule {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
  int degree = 0;  // precision: every polynomial of total degree <= degree is integrated exactly
                   // (>= the degree that was asked for)
};

// Highest degree quadrature() accepts.
inline constexpr int kMaxQuadratureDegree = 12;

// The cheapest rule available that integrates polynomials of total degree `degree` exactly on the
// reference cell of `type`. The rules are built once (thread-safe) and live for the program.
// Throws std::invalid_argument for degree < 0 or degree > kMaxQuadratureDegree.
const QuadratureRule& quadrature(CellType type, int degree);

// The default degree of a solid on cells of `type`: exact for the mass matrix of the cell's own
// shape functions (quadratic cells, tensor-product cells, and the fluid content of P1-P1 simplices
// with perfusion), one point for the constant strain of linear simplices.
int default_quadrature_degree(CellType type, bool perfusion);

// n-point Gauss–Jacobi rule for the weight (1-t)^alpha on [0,1] (alpha = 0: Gauss–Legendre),
// computed by Golub–Welsch and polished by Newton; exact for polynomials of degree 2n-1.
// Exposed for tests and for special integrals.
void gauss_jacobi_01(int n, int alpha, std::vector<double>& nodes, std::vector<double>& weights);

}  // namespace poroheart
