#include "output/cell_fields.hpp"

namespace poroheart {

void cell_stress(const SolidCellInput& in, bool perfusion, Mat3& sigma, double& J_avg, double* energy) {
  const Tabulation& tab = *in.u_space;
  const bool has_p = in.p_space != nullptr;
  PointKinematics k;
  TissueResponse resp;
  sigma.setZero();
  J_avg = 0.0;
  if (energy) *energy = 0.0;
  double volume = 0.0;
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    point_kinematics(tab, q, in.X, in.u, in.ncomp, {.strain_matrix = false, .inverse_C = has_p}, k);
    const double w = tab.rule->weights[q] * k.detJ0;
    tissue_stress(in, q, k, has_p && !perfusion, false, energy != nullptr, resp);
    Mat3 S = resp.S;
    if (has_p) S -= in.p.dot(in.p_space->N[q]) * k.J * k.C_inv;
    sigma += w * (k.F * S * k.F.transpose()) / k.J;
    J_avg += w * k.J;
    if (energy) *energy += w * resp.psi;
    volume += w;
  }
  sigma /= volume;
  J_avg /= volume;
}

void perfusion_cell_fields(const SolidCellInput& in, const Perfusion& perfusion, PerfusionCellFields& out) {
  const Tabulation& tab = *in.u_space;
  PointKinematics k;
  GradientMatrix G;
  out = PerfusionCellFields{};
  double volume = 0.0;
  Vec3 grad_p = Vec3::Zero();
  const bool constant_geometry = affine(in.type);
  for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
    if (q == 0 || !constant_geometry) {
      point_kinematics(tab, q, in.X, in.u, in.ncomp, {}, k);
      pressure_gradients(in.p_space->dN[q], k.jac_inv, G);
      grad_p = G.transpose() * in.p;
    }
    const double w = tab.rule->weights[q] * k.detJ0;
    Porosity phi;
    if (!perfusion.porosity->evaluate(k.J, in.p.dot(in.p_space->N[q]), phi)) phi.phi = 0.0;
    Permeability perm;
    perfusion.permeability->evaluate(phi.phi, frame_of(in, q), perm);
    const Vec3 Q = -(perm.K * grad_p) / perfusion.viscosity;
    out.porosity += w * phi.phi;
    out.fluid_content += w * k.J * phi.phi;
    out.flux += w * (k.F * Q) / k.J;
    volume += w;
  }
  out.content = out.fluid_content;
  out.porosity /= volume;
  out.fluid_content /= volume;
  out.flux /= volume;
}

}  // namespace poroheart
