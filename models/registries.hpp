#pragma once
// All model registries, owned by main (not a singleton), so tests build their own.
#include "core/registry.hpp"
#include "models/activation_model.hpp"
#include "models/circulation_model.hpp"
#include "models/perfusion_model.hpp"
#include "models/tissue_model.hpp"

namespace poroheart {

struct Registries {
  Registry<TissueModel> tissue{"tissue"};
  Registry<PorosityLaw> porosity{"porosity"};
  Registry<PermeabilityLaw> permeability{"permeability"};
  Registry<ActivationModel> activation{"activation"};
  Registry<CirculationModel> circulation{"circulation"};
};

// Registers every built-in model of every family (PETSc TSRegisterAll).
void register_builtin(Registries& r);

}  // namespace poroheart
