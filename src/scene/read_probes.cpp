// The `probes` block of a scene: what probes.csv records at every accepted step.
#include <algorithm>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "fem/locate_point.hpp"
#include "mesh/topology.hpp"
#include "scene/readers.hpp"

namespace poroheart {

std::vector<ProbeSpec> read_probes(const ConfigNode& node, const Scene& scene) {
  const Mesh& mesh = scene.mesh;
  std::vector<ProbeSpec> probes;
  std::set<std::string> names;
  for (const auto& p : node.items()) {
    ProbeSpec spec;
    spec.name = p.string("name");
    if (!names.insert(spec.name).second) p.child("name").fail("two probes named '" + spec.name + "'");
    const std::string type = p.child("type").as_choice({"position", "displacement", "pressure", "reaction_force",
                                                        "cavity_volume", "fluid_mass", "fluid_outflow",
                                                        "active_tension", "pressure_max", "pressure_min",
                                                        "activation_time", "potential", "strain_energy",
                                                        "kinetic_energy"});
    const bool ep_probe = type == "activation_time" || type == "potential";
    if (ep_probe && !scene.electrophysiology) p.child("type").fail("'" + type + "' needs an electrophysiology block");
    if (!ep_probe && !scene.mechanics) p.child("type").fail("'" + type + "' needs mechanics (a materials block)");
    if ((type == "pressure_max" || type == "pressure_min") && !scene.solid.has_pressure())
      p.child("type").fail("'" + type + "' needs a pressure field (a perfusion block or the mixed formulation)");
    if ((type == "fluid_mass" || type == "fluid_outflow") && !scene.solid.perfusion)
      p.child("type").fail("'" + type + "' needs a perfusion block");
    if (type == "kinetic_energy" && !scene.solid.inertia)
      p.child("type").fail("'kinetic_energy' needs solid.dynamics: inertia");
    if (type == "position" || type == "displacement" || type == "pressure" || ep_probe) {
      spec.kind = type == "position" ? ProbeKind::Position
                  : type == "displacement" ? ProbeKind::Displacement
                  : type == "pressure" ? ProbeKind::Pressure
                  : type == "activation_time" ? ProbeKind::ActivationTime
                                               : ProbeKind::Potential;
      spec.point = read_vector(p.child("point"), mesh.dim);
      std::size_t cell = 0;
      Eigen::VectorXd N;
      if (!locate_point(mesh, spec.point, cell, N)) {
        std::ostringstream s;
        s << "probe '" << spec.name << "': the point (" << spec.point.x() << ", " << spec.point.y() << ", "
          << spec.point.z() << ") is not inside the mesh " << scene.mesh_file;
        p.child("point").fail(s.str());
      }
      if (spec.kind == ProbeKind::Pressure && !scene.solid.has_pressure())
        p.child("type").fail("this scene has no pressure field (no perfusion block, formulation is not 'mixed')");
    } else if (type == "fluid_mass") {
      spec.kind = ProbeKind::FluidMass;
    } else if (type == "strain_energy" || type == "kinetic_energy") {  // of the whole body (uJ)
      spec.kind = type == "strain_energy" ? ProbeKind::StrainEnergy : ProbeKind::KineticEnergy;
    } else if (type == "pressure_max" || type == "pressure_min") {  // over the pressure nodes (of a region)
      spec.kind = type == "pressure_max" ? ProbeKind::PressureMax : ProbeKind::PressureMin;
      if (auto r = p.optional_child("region")) {
        try {
          spec.region = region_tag(mesh, r->as_string());
        } catch (const InputError& e) {
          r->fail(e.what());
        }
      }
    } else if (type == "active_tension") {  // the tension of a region's activation model
      spec.kind = ProbeKind::ActiveTension;
      const std::string region = p.string("region");
      const auto it = std::find_if(scene.materials.begin(), scene.materials.end(),
                                   [&](const Material& m) { return m.region == region; });
      if (it == scene.materials.end()) p.child("region").fail("no material for region '" + region + "'");
      if (!it->activation) p.child("region").fail("region '" + region + "' has no activation model");
      spec.tag = it->tag;
    } else {
      spec.kind = type == "reaction_force" ? ProbeKind::ReactionForce
                                           : (type == "cavity_volume" ? ProbeKind::CavityVolume : ProbeKind::FluidOutflow);
      spec.surface = p.string("surface");
      try {
        spec.tag = surface_tag(mesh, spec.surface);
      } catch (const InputError& e) {
        p.child("surface").fail(e.what());
      }
    }
    probes.push_back(spec);
  }
  return probes;
}

}  // namespace poroheart
