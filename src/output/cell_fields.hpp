#pragma once
// Point values of one cell for output, averaged over its quadrature points (post-processing of
// the solid and the fluid; nothing here enters the solve).
#include "physics/solid_element.hpp"

namespace poroheart {

// Cauchy stress sigma = J^-1 F S_total F^T, and when `energy` is given the cell's stored
// energy int psi dV (reference volume, kPa mm^3 = uJ; the passive parts, as the formulation uses
// them: the mixed one has no volumetric part). `perfusion`: the pressure is the pore pressure.
void cell_stress(const SolidCellInput& in, bool perfusion, Mat3& sigma, double* energy = nullptr);

// The cell's mean volume ratio J = det F over its quadrature points (kinematics alone).
double cell_volume_ratio(const SolidCellInput& in);

// Porosity, fluid content J phi, and the relative Darcy flux in the current configuration,
// w = J^-1 F Q = -(k / mu_f) grad_x p.
struct PerfusionCellFields {
  double porosity = 0.0, fluid_content = 0.0;
  Vec3 flux = Vec3::Zero();
};
void perfusion_cell_fields(const SolidCellInput& in, const Perfusion& perfusion, PerfusionCellFields& out);
// The cell's fluid volume int J phi dV alone (a probe's per-step sum: no permeability, no flux).
double cell_fluid_volume(const SolidCellInput& in, const Perfusion& perfusion);

// The fluid volume rate (mm^3/s) out of the cell through one of its boundary facets (reference
// nodes Xf, type facet_type): int Q.N dA over the facet with the rule of `degree`, where
// Q = -(K / mu_f) Grad p is the referential Darcy flux (physics/darcy_element.hpp) of the cell's
// own fields at each facet point (the permeability in the frame of the cell's first quadrature
// point). Computed from the solution alone, not from the residual: the mass balance against it
// can fail. Throws std::runtime_error where the porosity law has no solution at a facet point.
double facet_outflow(const SolidCellInput& in, const Perfusion& perfusion, CellType facet_type, const NodeMatrix& Xf,
                     int degree);

}  // namespace poroheart
