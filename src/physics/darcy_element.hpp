#pragma once
// The fluid mass balance of the saturated porous tissue at one quadrature point (Vuong, Yoshihara
// & Wall, CMAME 283 (2015) 1240, eq. 47, in the reference configuration, Biot coefficient 1):
//   d(J phi)/dt + Div Q = 0,   Q = -(K / mu_f) Grad p   (the pulled-back Darcy flux J F^-1 w),
// discretised in time by one-step-theta on the fluid content m = J phi(J, p):
//   (m - m_n) + dt [theta Div Q + (1 - theta) Div Q_n] = 0.
// The weak form is multiplied by -1 (per unit dt already), which makes the coupled u/p tangent
// symmetric for incompressible constituents (dm/dJ = 1):
//   R_p,a = -int [ N_a (m - m_n) + tau Grad N_a.(Grad p - Grad p_n)
//                  + dt theta Grad N_a.(K/mu) Grad p + dt (1-theta) Grad N_a.(K_n/mu) Grad p_n ] dV
//           + dt int_Gamma N_a qbar_in dA   (facet_terms.hpp, fluid_inflow),
// with the optional equal-order stabilisation tau (Aguilar et al., IJNME 75 (2008) 1282).
#include <Eigen/Dense>

#include "physics/perfusion.hpp"
#include "physics/solid_terms.hpp"

namespace poroheart {

// What the Darcy term of a cell needs beyond the solid's input: the laws, the step, and the cell's
// state at the last accepted step (the mass balance starts from it).
struct DarcyCellInput {
  const Perfusion* perfusion = nullptr;
  double dt = 0.0, theta = 1.0;
  double tau = 0.0;     // the cell's stabilisation (mm^2 / kPa)
  NodeMatrix u_n;       // displacement at the last accepted step
  Eigen::VectorXd p_n;  // corner pressures at the last accepted step
};

// The point's values the mass balance uses.
struct MassBalancePoint {
  double w = 0.0;                      // quadrature weight times reference volume
  const FiberFrame* frame = nullptr;   // the fiber frame there (anisotropic permeability)
  const Eigen::VectorXd* N = nullptr;  // pressure shape functions
  GradientMatrix G;                    // their reference gradients (np x 3)
  double J = 1.0, J_n = 1.0;           // det F now and at the last accepted step
  double p = 0.0, p_n = 0.0;           // pressure now and at the last accepted step
  Vec3 grad_p = Vec3::Zero(), grad_p_n = Vec3::Zero();
};

// Adds the point's mass-balance residual to out.R.tail(np) and, when dJ_du is given, its tangent
// to the pressure rows of out.K (columns: the nu displacement dofs, then the np pressures).
// Returns false if the porosity law has no solution at (J, p) or (J_n, p_n).
bool mass_balance_point(const DarcyCellInput& in, const MassBalancePoint& pt, const DofVector* dJ_du,
                        SolidCellOutput& out);

}  // namespace poroheart
