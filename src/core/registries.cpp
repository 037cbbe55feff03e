#include "core/registries.hpp"

#include "models/tissue/register.hpp"

namespace poroheart {

void register_builtin(Registries& r) { register_tissue_models(r.tissue); }

}  // namespace poroheart
