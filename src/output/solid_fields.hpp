#pragma once
// Post-processing of the solid (and its pore fluid) at a state U: the fields a VTU piece shows
// and the integrals the probes report. Fields are of the cells this rank assembles
// (problem.dofs().my_cells, in that order); the integrals are collective (all ranks call them).
#include <functional>
#include <vector>

#include "physics/solid_problem.hpp"

namespace poroheart {

// Displacement (3 per node) and pressure (1 per node, empty without a pressure field; mid-edge
// nodes interpolate their edge) at `nodes`, which must be nodes of this rank's cells.
void node_fields(SolidProblem& problem, Vec U, const std::vector<std::int64_t>& nodes, std::vector<double>& u,
                 std::vector<double>& p);
// Cell-averaged J of each cell.
std::vector<double> volume_ratios(SolidProblem& problem, Vec U);
// Cell-averaged Cauchy stress (9 components per cell, row-major), with the committed history.
std::vector<double> cauchy_stresses(SolidProblem& problem, Vec U, double t);
// Porosity, fluid content J phi, and the relative Darcy flux w (3 per cell, mm/s) of each cell.
void perfusion_fields(SolidProblem& problem, Vec U, std::vector<double>& phi, std::vector<double>& content,
                      std::vector<double>& flux);
// The active tension (kPa) of each cell as the assembly sees it: the region's, electrophysiology's
// per cell, or the mean over the cell's quadrature points.
std::vector<double> active_tensions(SolidProblem& problem);
// The fiber frame of each cell: the mean over its quadrature points, orthonormalised.
std::vector<FiberFrame> cell_frames(SolidProblem& problem);

// Collective: the stored energy int psi dV (kPa mm^3 = uJ) of the whole body at U, time t.
double strain_energy(SolidProblem& problem, Vec U, double t);
// Collective: the kinetic energy V^T M V / 2 (kg mm^2/s^2 = uJ) at velocity V (inertia only).
double kinetic_energy(const SolidProblem& problem, Vec V);
// Collective: the fluid mass int rho_f J phi dV (kg) in the porous regions.
double fluid_mass(SolidProblem& problem, Vec U);
// Collective: the fluid volume rate (mm^3/s) out through surface `tag` at U, from the Darcy flux of
// the solution at the surface's quadrature points (cell_fields.hpp, facet_outflow).
double darcy_outflow(SolidProblem& problem, Vec U, int tag);
// Collective: the prescribed inflow (mm^3/s) through surface `tag` over the last step
// (theta-weighted, as the mass balance sees it), 0 where the surface has no inflow condition.
double prescribed_inflow(const SolidProblem& problem, int tag, double t);
// Collective: int (p_h - p_exact)^2 dV and int p_exact^2 dV at time t (verification).
void pressure_error(SolidProblem& problem, Vec U, double t, const std::function<double(const Vec3&, double)>& exact,
                    double& error2, double& reference2);

}  // namespace poroheart
