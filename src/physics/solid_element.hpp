#pragma once
// One cell of the total-Lagrangian finite-strain solid (Bonet & Wood 2008, ch. 9; Zienkiewicz &
// Taylor vol. 2, ch. 10): residual R = f_int - f_ext and tangent K = dR/du, summed over the cell's
// quadrature points from the terms of its formulation (solid_terms.hpp, darcy_element.hpp):
//   displacement:  the tissue stress S (with its volumetric part);
//   mixed (Taylor–Hood, incompressible tissue, Pi = W - p (J - 1)):
//                  S_total = S_dev - p J C^-1, and the constraint R_p = -int q (J - 1) dV;
//   poroelastic (Biot coefficient 1; Vuong et al. 2015): the same S_total with p the pore
//                  pressure, and the fluid mass balance in place of the constraint.
// Element dofs: [u of node 0 (ncomp), u of node 1, ...] then [p of corner 0, 1, ...].
#include <span>

#include "physics/darcy_element.hpp"
#include "physics/material.hpp"
#include "physics/stretch_tension.hpp"

namespace poroheart {

struct SolidCellInput {
  CellType type = CellType::Tet4;
  int ncomp = 3;
  const Tabulation* u_space = nullptr;  // shape functions of the displacement
  const Tabulation* p_space = nullptr;  // shape functions of the pressure (corners), if any
  const Material* material = nullptr;
  std::span<const FiberFrame> frames;   // per quadrature point (empty: the material's own frame)
  NodeMatrix X, u;                      // reference coordinates and displacement
  const AffineGeometry* geometry = nullptr;  // X's kept gradients (affine cells), else computed here
  CurvedGeometry curved;                // or per quadrature point (other cells; empty: computed here)
  Eigen::VectorXd p;                    // corner pressures (mixed or perfusion)
  double t = 0.0, dt = 0.0;
  double Ta = 0.0;  // active tension of the cell's region (kPa), from its activation model
  // 1/mu of the equal-order mixed formulation's pressure projection (1/kPa; solid_terms.hpp,
  // pressure_projection); 0 on Taylor-Hood cells.
  double pressure_projection = 0.0;
  std::span<const double> point_Ta;     // per quadrature point (kPa), where the activation varies in space
  // A tension that responds to the fibre stretch, in place of Ta and point_Ta, at the cell's points
  // first_point + q; the stretch of each point is written to `stretch` where it is not empty.
  const StretchTension* stretch_tension = nullptr;
  std::size_t first_point = 0;
  std::span<double> stretch;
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

// The kinematics at point q of the cell for displacement u: from the kept geometry of an affine
// or curved cell where there is one, else from its coordinates.
inline void cell_kinematics(const SolidCellInput& in, std::size_t q, const NodeMatrix& u, KinematicsNeeds needs,
                            PointKinematics& k) {
  if (in.geometry) point_kinematics(*in.geometry, u, in.ncomp, needs, k);
  else if (!in.curved.detJ0.empty()) point_kinematics(in.curved, q, u, in.ncomp, needs, k);
  else point_kinematics(*in.u_space, q, in.X, u, in.ncomp, needs, k);
}

// The tissue at point q with kinematics k: its stress and tangent (and history update), of the
// material's summands that `parts` selects. `mixed`: the pressure field replaces the volumetric parts.
void tissue_stress(const SolidCellInput& in, std::size_t q, const PointKinematics& k, bool mixed, bool tangent,
                   bool energy, TissueResponse& out, Material::Parts parts = Material::Parts::all);

// Residual (and tangent when want_tangent) of one cell. With a pressure field, `darcy` makes it
// the pore pressure of Darcy flow; without, the incompressibility multiplier.
void solid_cell(const SolidCellInput& in, const DarcyCellInput* darcy, bool want_tangent, SolidCellOutput& out);

// The last accepted step's part of the mass balance at each quadrature point of a porous cell,
// from its displacement u_n and corner pressures p_n then (X, spaces and frames as in `in`);
// false if the porosity law has no solution at a point.
bool previous_points(const SolidCellInput& in, const DarcyCellInput& darcy, const NodeMatrix& u_n,
                     const Eigen::VectorXd& p_n, std::span<PreviousPoint> out);

// Consistent mass matrix rho int N_a N_b dV I (displacement dofs only).
void mass_cell(const SolidCellInput& in, double density, ElementMatrix& M);

}  // namespace poroheart
