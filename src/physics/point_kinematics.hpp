#pragma once
// The kinematics of a cell at one quadrature point, computed once and shared by every term that
// integrates there (total Lagrangian; Bonet & Wood 2008, ch. 9):
//   Grad N_a = dN_a/dxi J0^-1,  F = I + sum_a u_a (x) Grad N_a,  J = det F,  C^-1 = (F^T F)^-1,
// and the strain-displacement matrix B (dE_voigt = B du, Bonet & Wood eq. 9.4).
#include <Eigen/Dense>

#include "fem/reference_element.hpp"
#include "models/tissue_model.hpp"

namespace poroheart {

using NodeMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3>;  // one row per node
// Per-point work arrays with a bounded size live on the stack: no allocation in the kernels.
constexpr int kMaxNodes = 27;  // largest cell (Tet10 now; room for Hex27)
using GradientMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxNodes, 3>;  // row a: Grad N_a
using DofVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 3 * kMaxNodes, 1>;  // one per u dof
using StrainMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 3 * kMaxNodes>;

// What a term needs beyond the gradients, F and J.
struct KinematicsNeeds {
  bool strain_matrix = false;  // B
  bool inverse_C = false;      // C^-1
};

struct PointKinematics {
  GradientMatrix grad;  // Grad N_a of the displacement space, one row per node
  Mat3 jac_inv;         // inverse of the geometry Jacobian dX/dxi (gradients of other spaces)
  double detJ0 = 0.0;   // reference volume per reference-cell volume
  Mat3 F = Mat3::Identity();
  double J = 1.0;
  Mat3 C_inv = Mat3::Identity();
  StrainMatrix B;       // 6 x (nodes ncomp)
};

// Gradients of the shape functions dN (reference cell) in the reference configuration of a cell
// with nodes X, its volume factor, and optionally the inverse of the geometry Jacobian.
void reference_gradients(const Eigen::MatrixXd& dN, const NodeMatrix& X, GradientMatrix& grad, double& detJ,
                         Mat3* jac_inv = nullptr);
// Gradients of another space's shape functions on the same cell (the pressure's corners).
void pressure_gradients(const Eigen::MatrixXd& dN, const Mat3& jac_inv, GradientMatrix& grad);

// The kinematics at point q of `tab` for a cell with nodes X and displacement u (ncomp
// components per node).
void point_kinematics(const Tabulation& tab, std::size_t q, const NodeMatrix& X, const NodeMatrix& u, int ncomp,
                      KinematicsNeeds needs, PointKinematics& k);

// Linear simplices map affinely onto the reference cell: their shape-function gradients, and so
// F and J, are the same at every quadrature point (computed at the first one only).
bool affine(CellType t);

}  // namespace poroheart
