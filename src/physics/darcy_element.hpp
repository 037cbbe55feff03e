#pragma once
// Element kernels of the fluid mass balance of the saturated porous tissue (Vuong, Yoshihara &
// Wall, CMAME 283 (2015) 1240, eq. 47, in the reference configuration, Biot coefficient 1):
//   d(J phi)/dt + Div Q = 0,   Q = -(K / mu_f) Grad p   (the pulled-back Darcy flux J F^-1 w),
// discretised in time by one-step-theta on the fluid content m = J phi(J, p):
//   (m - m_n) + dt [theta Div Q + (1 - theta) Div Q_n] = 0.
// The weak form is multiplied by -1 (per unit dt already), which makes the coupled u/p tangent
// symmetric for incompressible constituents (dm/dJ = 1):
//   R_p,a = -int [ N_a (m - m_n) + tau Grad N_a.(Grad p - Grad p_n)
//                  + dt theta Grad N_a.(K/mu) Grad p + dt (1-theta) Grad N_a.(K_n/mu) Grad p_n ] dV
//           + dt int_Gamma N_a qbar_in dA,
// with the optional equal-order stabilisation tau (Aguilar et al., IJNME 75 (2008) 1282).
#include <Eigen/Dense>

#include "physics/solid_element.hpp"

namespace poroheart {

// What the solid kernel knows at one quadrature point of a poroelastic cell.
struct MassBalancePoint {
  double w = 0.0;                     // quadrature weight times reference volume
  const FiberFrame* frame = nullptr;   // the fiber frame there (anisotropic permeability)
  const Eigen::VectorXd* N = nullptr;  // pressure shape functions
  GradientMatrix G;                   // their reference gradients (np x 3)
  double J = 1.0, J_n = 1.0;          // det F now and at the last accepted step
  double p = 0.0, p_n = 0.0;          // pressure now and at the last accepted step
  Vec3 grad_p = Vec3::Zero(), grad_p_n = Vec3::Zero();
};

// Adds the point's mass-balance residual to out.R.tail(np) and, when dJ_du is given, its tangent
// to the pressure rows of out.K (columns: the nu displacement dofs, then the np pressures).
// Returns false if the porosity law has no solution at (J, p) or (J_n, p_n).
bool mass_balance_point(const SolidCellInput& in, const MassBalancePoint& pt, const DofVector* dJ_du,
                        SolidCellOutput& out);

// Prescribed inflow qbar (volume per reference area and time) on a facet, over a step:
// R_a += dt int N_a qbar dA on the facet's corner (pressure) nodes; `in` uses the linear facet.
// Its tangent is zero (K set only when want_tangent).
void fluid_inflow(const FacetInput& in, double qbar_dt, bool want_tangent, SolidCellOutput& out);

// Point values of the perfusion fields of one cell, averaged over its quadrature points:
// porosity, fluid content J phi, and the relative Darcy flux in the current configuration,
// w = J^-1 F Q = -(k / mu_f) grad_x p. Returns the cell's fluid volume int J phi dV in `content`.
struct PerfusionCellFields {
  double porosity = 0.0, fluid_content = 0.0, content = 0.0;
  Vec3 flux = Vec3::Zero();
};
void perfusion_cell_fields(const SolidCellInput& in, PerfusionCellFields& out);

}  // namespace poroheart
