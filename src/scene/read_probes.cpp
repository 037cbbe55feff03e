// The `probes` block of a scene: what probes.csv records at every accepted step, each probe a
// type of the probe registry (output/probes/) with its own keys.
#include <set>

#include "scene/readers.hpp"

namespace poroheart {

std::vector<std::shared_ptr<Probe>> read_probes(const ConfigNode& node, const Scene& scene,
                                                const Registry<Probe>& types, MPI_Comm comm) {
  const ProbeScene setup{comm,
                         scene.mesh,
                         scene.mesh_file,
                         scene.mechanics,
                         scene.electrophysiology.has_value(),
                         scene.mechanics && scene.solid.has_pressure(),
                         scene.solid.perfusion != nullptr,
                         scene.solid.inertia,
                         scene.materials,
                         scene.circulation ? scene.circulation->model.get() : nullptr,
                         scene.contact.has_value()};
  std::vector<std::shared_ptr<Probe>> probes;
  std::set<std::string> names;
  for (const auto& p : node.items()) {
    const std::string name = p.string("name");
    if (!names.insert(name).second) p.child("name").fail("two probes named '" + name + "'");
    const std::string type = p.child("type").as_choice(types.names());
    std::shared_ptr<Probe> probe = types.create(p);
    probe->identify(name, type);
    probe->setup(p, setup);
    probes.push_back(std::move(probe));
  }
  return probes;
}

}  // namespace poroheart
