#pragma once
// Element kernels of total-Lagrangian finite-strain solid mechanics (Bonet & Wood 2008, ch. 9;
// Zienkiewicz & Taylor vol. 2, ch. 10). Residual R = f_int - f_ext, tangent K = dR/du.
//   f_int_a = int_Omega0 B_a^T S dV,      K_ab = int B_a^T D B_b + (grad N_a . S grad N_b) I dV
// Mixed (Taylor–Hood) formulation for incompressible tissue (Pi = W - p (J - 1)):
//   S_total = S_dev - p J C^-1,   R_p = -int q (J - 1) dV.
// Poroelastic (Biot coefficient 1; Vuong et al. 2015): the same S_total with p the pore pressure
// and the fluid mass balance in place of the incompressibility row, see darcy_element.hpp.
// Element dofs: [u of node 0 (ncomp), u of node 1, ...] then [p of corner 0, 1, ...].
#include <Eigen/Dense>
#include <span>

#include "fem/reference_element.hpp"
#include "physics/material.hpp"
#include "physics/perfusion.hpp"

namespace poroheart {

using NodeMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3>;  // one row per node
using ElementVector = Eigen::VectorXd;
using ElementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// Per-point work arrays with a bounded size live on the stack: no allocation in the kernels.
constexpr int kMaxNodes = 27;  // largest cell (Tet10 now; room for Hex27)
using GradientMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxNodes, 3>;  // row a: Grad N_a
using DofVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 3 * kMaxNodes, 1>;  // one per u dof

struct SolidCellInput {
  CellType type = CellType::Tet4;
  int ncomp = 3;
  const Tabulation* u_space = nullptr;  // shape functions of the displacement
  const Tabulation* p_space = nullptr;  // shape functions of the pressure (corners), mixed only
  const Material* material = nullptr;
  std::span<const FiberFrame> frames;   // per quadrature point (empty: the material's own frame)
  NodeMatrix X, u;                      // reference coordinates and displacement
  Eigen::VectorXd p;                    // corner pressures (mixed or perfusion)
  double t = 0.0, dt = 0.0;
  double Ta = 0.0;  // active tension of the cell's region (kPa), from its activation model
  std::span<const double> point_Ta;     // per quadrature point (kPa), where the activation varies in space
  // Perfusion: the laws, the last accepted state (u_n, p_n), theta and the stabilisation tau.
  const Perfusion* perfusion = nullptr;
  NodeMatrix u_n;
  Eigen::VectorXd p_n;
  double theta = 1.0, tau = 0.0;
  // Point history of the cell: state_stride values per quadrature point (empty: none).
  std::span<const double> state_n;
  std::span<double> state;
  int state_stride = 0;
};

inline const FiberFrame& frame_of(const SolidCellInput& in, std::size_t q) {
  return in.frames.empty() ? in.material->frame : in.frames[q];
}

inline double tension_of(const SolidCellInput& in, std::size_t q) {
  return in.point_Ta.empty() ? in.Ta : in.point_Ta[q];
}

struct SolidCellOutput {
  ElementVector R;
  ElementMatrix K;
  double min_J = 1.0;  // smallest det F over the quadrature points
  bool porosity_ok = true;  // false: a point has no porosity in (0, 1)
};

// Gradients of the shape functions dN (reference cell) in the reference configuration of a cell
// with nodes X, its volume weight, and optionally the inverse of the geometry Jacobian (for the
// gradients of another space on the same cell, pressure_gradients).
void reference_gradients(const Eigen::MatrixXd& dN, const NodeMatrix& X, GradientMatrix& grad, double& detJ,
                         Mat3* jac_inv = nullptr);
void pressure_gradients(const Eigen::MatrixXd& dN, const Mat3& jac_inv, GradientMatrix& grad);

// Residual (and tangent when want_tangent) of one cell.
void solid_cell(const SolidCellInput& in, bool want_tangent, SolidCellOutput& out);

// Consistent mass matrix rho int N_a N_b dV I (displacement dofs only).
void mass_cell(const SolidCellInput& in, double density, ElementMatrix& M);

// Cauchy stress sigma = J^-1 F S_total F^T and J, averaged over the cell's quadrature points, and
// when `energy` is given, the cell's stored energy int psi dV (reference volume, kPa mm^3 = uJ;
// the passive parts, as the formulation uses them: the mixed one has no volumetric part).
void solid_cell_stress(const SolidCellInput& in, Mat3& sigma, double& J, double* energy = nullptr);

// Facet kernels, on nodes x (current positions) / X (reference). Dofs: ncomp per facet node.
struct FacetInput {
  CellType type = CellType::Tri3;
  int ncomp = 3;
  const Tabulation* space = nullptr;
  NodeMatrix X, u;
};
// Follower pressure p on the deformed facet: R_a += p int N_a n da (n outward).
void follower_pressure(const FacetInput& in, double p, bool want_tangent, SolidCellOutput& out);
// Dead traction t0 per reference area: R_a -= int N_a t0 dA (its tangent is zero).
void dead_traction(const FacetInput& in, const Vec3& t0, bool want_tangent, SolidCellOutput& out);
// Robin spring: R_a += k int N_a u dA (or k (u.N) N for normal_only).
void spring(const FacetInput& in, double k, bool normal_only, bool want_tangent, SolidCellOutput& out);

}  // namespace poroheart
