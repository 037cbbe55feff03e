#include "models/circulation/register.hpp"

namespace poroheart {

void register_circulation_models(Registry<CirculationModel>& r) {
#define POROHEART_CALL(name) register_##name(r);
  POROHEART_CIRCULATION_MODELS(POROHEART_CALL)
#undef POROHEART_CALL
}

}  // namespace poroheart
