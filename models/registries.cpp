#include "models/registries.hpp"

#include "models/activation/register.hpp"
#include "models/circulation/register.hpp"
#include "models/perfusion/register.hpp"
#include "models/tissue/register.hpp"

namespace poroheart {

void register_builtin(Registries& r) {
  register_tissue_models(r.tissue);
  register_porosity_laws(r.porosity);
  register_permeability_laws(r.permeability);
  register_activation_models(r.activation);
  register_circulation_models(r.circulation);
}

}  // namespace poroheart
