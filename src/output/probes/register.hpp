#pragma once
// The built-in probe types: one file each in output/probes/, one register_* function each.
#include "output/probe.hpp"

namespace poroheart {

void register_point_motion(Registry<Probe>& r);
void register_point_pressure(Registry<Probe>& r);
void register_reaction_force(Registry<Probe>& r);
void register_cavity_volume(Registry<Probe>& r);
void register_fluid_mass(Registry<Probe>& r);
void register_fluid_outflow(Registry<Probe>& r);
void register_active_tension(Registry<Probe>& r);
void register_pressure_extremum(Registry<Probe>& r);
void register_electrophysiology_point(Registry<Probe>& r);
void register_body_energy(Registry<Probe>& r);

}  // namespace poroheart
