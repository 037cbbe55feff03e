// The built-in probe types: one line each.
#include "output/probes/register.hpp"

namespace poroheart {

void register_probes(Registry<Probe>& r) {
  register_point_motion(r);
  register_point_pressure(r);
  register_reaction_force(r);
  register_cavity_volume(r);
  register_fluid_mass(r);
  register_fluid_outflow(r);
  register_active_tension(r);
  register_pressure_extremum(r);
  register_electrophysiology_point(r);
  register_body_energy(r);
}

}  // namespace poroheart
