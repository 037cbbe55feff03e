#pragma once
// Darcy perfusion of the tissue (Vuong, Yoshihara & Wall, CMAME 283 (2015) 1240): the laws and
// fluid constants a scene's `perfusion` block names. A scene without the block has none of it.
#include <memory>
#include <vector>

#include "models/perfusion_model.hpp"
#include "physics/material.hpp"

namespace poroheart {

struct Perfusion {
  std::shared_ptr<const PorosityLaw> porosity;
  std::shared_ptr<const PermeabilityLaw> permeability;
  double viscosity = 1.0e-4;   // mu_f (kPa s)
  double density = 1.0e-6;     // rho_f (kg/mm^3)
  // Equal-order (P1-P1) pressure stabilisation (Aguilar, Gaspar, Lisbona & Rodrigo, IJNME 75
  // (2008) 1282): tau int Grad q . Grad (p - p_n) dV with tau = h^2 / (4 M), M the drained
  // constrained modulus; 0 switches it off (Taylor–Hood needs none).
  double stabilization_modulus = 0.0;
};

// The default M of the stabilisation: the largest normal stiffness dS_ii/dE_ii of the materials
// at rest (lambda + 2 mu for isotropic laws).
double rest_normal_stiffness(const std::vector<Material>& materials, int dim);

}  // namespace poroheart
