#pragma once
// Point values of one cell for output, averaged over its quadrature points (post-processing of
// the solid and the fluid; nothing here enters the solve).
#include "physics/solid_element.hpp"

namespace poroheart {

// Cauchy stress sigma = J^-1 F S_total F^T and J, and when `energy` is given the cell's stored
// energy int psi dV (reference volume, kPa mm^3 = uJ; the passive parts, as the formulation uses
// them: the mixed one has no volumetric part). `perfusion`: the pressure is the pore pressure.
void cell_stress(const SolidCellInput& in, bool perfusion, Mat3& sigma, double& J, double* energy = nullptr);

// Porosity, fluid content J phi, and the relative Darcy flux in the current configuration,
// w = J^-1 F Q = -(k / mu_f) grad_x p; `content` is the cell's fluid volume int J phi dV.
struct PerfusionCellFields {
  double porosity = 0.0, fluid_content = 0.0, content = 0.0;
  Vec3 flux = Vec3::Zero();
};
void perfusion_cell_fields(const SolidCellInput& in, const Perfusion& perfusion, PerfusionCellFields& out);

}  // namespace poroheart
