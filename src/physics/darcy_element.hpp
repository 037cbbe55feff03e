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
#include <span>

#include "physics/perfusion.hpp"
#include "physics/solid_terms.hpp"

namespace poroheart {

// The last accepted step's part of a point's mass balance: fixed while Newton iterates on a step,
// so computed once per step (solid_element.hpp, previous_points).
struct PreviousPoint {
  double m = 0.0;               // fluid content m_n = J_n phi(J_n, p_n)
  Vec3 grad_p = Vec3::Zero();   // Grad p_n
  Vec3 flux = Vec3::Zero();     // dt (1 - theta) (K_n/mu) Grad p_n (0 for theta = 1)
};

// What the Darcy term of a cell needs beyond the solid's input: the laws, the step, and the
// cell's last accepted state at its quadrature points (the mass balance starts from it).
struct DarcyCellInput {
  const Perfusion* perfusion = nullptr;
  double dt = 0.0, theta = 1.0;
  double tau = 0.0;  // the cell's stabilisation (mm^2 / kPa)
  std::span<const PreviousPoint> previous;  // one per quadrature point
};

// The point's values the mass balance uses.
struct MassBalancePoint {
  double w = 0.0;                      // quadrature weight times reference volume
  const FiberFrame* frame = nullptr;   // the fiber frame there (anisotropic permeability)
  const Eigen::VectorXd* N = nullptr;  // pressure shape functions
  GradientMatrix G;                    // their reference gradients (np x 3)
  double J = 1.0;                      // det F
  double p = 0.0;                      // pressure
  Vec3 grad_p = Vec3::Zero();
  const PreviousPoint* previous = nullptr;  // the last accepted step there
};

// Adds the point's mass-balance residual to out.R.tail(np) and, when dJ_du is given, its tangent
// to the pressure rows of out.K (columns: the nu displacement dofs, then the np pressures).
// Returns false if the porosity law has no solution at (J, p).
bool mass_balance_point(const DarcyCellInput& in, const MassBalancePoint& pt, const DofVector* dJ_du,
                        SolidCellOutput& out);

// The last accepted step's part of the mass balance at a point with det F J_n, pressure p_n and
// pressure gradient grad_p_n; false if the porosity law has no solution there.
bool previous_point(const DarcyCellInput& in, const FiberFrame& frame, double J_n, double p_n, const Vec3& grad_p_n,
                    PreviousPoint& out);

}  // namespace poroheart
