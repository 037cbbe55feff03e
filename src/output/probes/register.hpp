#pragma once
// The built-in probe types: adding one is one line in its list below. X(name) stands for
// register_<name>(Registry<Base>&), defined in output/probes/<name>.cpp; the list is called in
// order.
#include "output/probe.hpp"

#define POROHEART_PROBES(X)  \
  X(point_motion)            \
  X(point_pressure)          \
  X(reaction_force)          \
  X(cavity_volume)           \
  X(circulation_state)       \
  X(blood_volume)            \
  X(contact)                 \
  X(fluid_mass)              \
  X(fluid_outflow)           \
  X(darcy_outflow)           \
  X(active_tension)          \
  X(pressure_extremum)       \
  X(electrophysiology_point) \
  X(body_energy)             \
  X(error_norm)

namespace poroheart {

#define POROHEART_DECLARE(name) void register_##name(Registry<Probe>& r);
POROHEART_PROBES(POROHEART_DECLARE)
#undef POROHEART_DECLARE
void register_probes(Registry<Probe>& r);

}  // namespace poroheart
