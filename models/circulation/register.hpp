#pragma once
// The built-in 0D circulation models: adding one is one line in the list below. X(name) stands
// for register_<name>(Registry<CirculationModel>&), defined in models/circulation/<name>.cpp.
#include "core/registry.hpp"
#include "models/circulation/ad_terms.hpp"

#define POROHEART_CIRCULATION_MODELS(X) \
  X(windkessel2)                        \
  X(windkessel3)                        \
  X(windkessel4)                        \
  X(valved_windkessel)                  \
  X(closed_loop_regazzoni)

namespace poroheart {

#define POROHEART_DECLARE(name) void register_##name(Registry<CirculationModel>& r);
POROHEART_CIRCULATION_MODELS(POROHEART_DECLARE)
#undef POROHEART_DECLARE
void register_circulation_models(Registry<CirculationModel>& r);

}  // namespace poroheart
