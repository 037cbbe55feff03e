// The `circulation` block of a scene: a 0D model of the circulation (models/circulation/) and the
// wall surface of each cavity it needs, coupled monolithically to the solid
// (coupling/circulation_problem.hpp). Each wall gets a follower-pressure condition whose value
// is the cavity's pressure, a state of the model.
//   circulation:
//     model: {type: windkessel2, R: 1.0e-4, C: 1.0e4}
//     cavities:
//       cavity: {surface: endocardium}          # origin: [x, y, z] for walls cut by several planes
//     preload: {duration: 0.1, pressures: {cavity: 1.0}}   # optional: fill to these pressures (kPa) first
#include "core/suggest.hpp"
#include "mesh/topology.hpp"
#include "scene/readers.hpp"

namespace poroheart {

Scene::Circulation read_circulation(const ConfigNode& node, Scene& scene, const Registries& registries) {
  if (!scene.mechanics) node.fail("a circulation is coupled to the cavities of a solid: the scene needs materials");
  if (scene.mesh.dim != 3) node.fail("a circulation needs cavity volumes, which need a 3D mesh");
  Scene::Circulation c;
  c.model = registries.circulation.create(node.child("model"));
  const std::vector<std::string> needed = c.model->cavities();
  const ConfigNode cavities = node.child("cavities");
  if (!cavities.is_map()) cavities.fail("expected a map from the model's cavities (" + join(needed) + ") to their walls");
  const std::vector<std::string> given = cavities.keys();
  for (const auto& name : given)
    if (std::find(needed.begin(), needed.end(), name) == needed.end())
      cavities.child(name).fail("the model '" + node.child("model").string("type") + "' has no cavity '" + name + "'" +
                                did_you_mean(name, needed) + "; its cavities: " + join(needed));
  for (const auto& name : needed) {
    if (std::find(given.begin(), given.end(), name) == given.end())
      cavities.fail("the model's cavity '" + name + "' has no wall: give " + name + ": {surface: NAME}");
    const ConfigNode cav = cavities.child(name);
    CavityLink link;
    link.name = name;
    link.surface = cav.string("surface");
    BoundaryCondition load;
    load.kind = BcKind::Pressure;
    load.surface = cav.string("surface");
    try {
      link.tag = load.tag = surface_tag(scene.mesh, load.surface);
    } catch (const InputError& e) {
      cav.child("surface").fail(e.what());
    }
    if (auto o = cav.optional_child("origin")) link.origin = read_vector(*o, 3);
    link.pressure_bc = scene.bcs.size();
    scene.bcs.push_back(load);
    c.cavities.push_back(link);
  }
  if (auto pre = node.optional_child("preload")) {
    c.preload.duration = pre->number("duration", Range::positive());
    if (c.preload.duration >= scene.time.t_end) pre->child("duration").fail("the preload must end before time.t_end");
    const ConfigNode pressures = pre->child("pressures");
    for (const auto& name : pressures.keys())
      if (std::find(needed.begin(), needed.end(), name) == needed.end())
        pressures.child(name).fail("the circulation has no cavity '" + name + "'" + did_you_mean(name, needed) +
                                   "; its cavities: " + join(needed));
    for (const auto& link : c.cavities) {
      if (!pressures.has(link.name))
        pressures.fail("give the end-diastolic pressure (kPa) of every cavity: '" + link.name + "' is missing");
      c.preload.pressures.push_back(pressures.number(link.name));
    }
  }
  return c;
}

}  // namespace poroheart
