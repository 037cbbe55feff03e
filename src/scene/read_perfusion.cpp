// The `perfusion` block of a scene: Darcy flow in the tissue, a pore-pressure field on the corner
// nodes, P1-P1 (stabilised) on linear cells, Taylor–Hood on quadratic ones. One block for every
// region, or, where the bodies of a scene differ (a porous body beside an impervious one, two
// porous media), a list of blocks each naming its `regions`; a region in no block is impervious.
#include <set>

#include "mesh/topology.hpp"
#include "scene/readers.hpp"

namespace poroheart {
namespace {

std::shared_ptr<const Perfusion> read_block(const ConfigNode& pf, const Mesh& mesh,
                                            const std::vector<Material>& materials, const Registries& registries) {
  auto perf = std::make_shared<Perfusion>();
  perf->porosity = registries.porosity.create(pf.child("porosity"));
  perf->permeability = registries.permeability.create(pf.child("permeability"));
  if (auto fl = pf.optional_child("fluid")) {
    perf->viscosity = fl->number("viscosity", perf->viscosity, Range::positive());
    perf->density = fl->number("density", perf->density, Range::positive());
  }
  const bool equal_order = nodes_per_cell(mesh.cells.type) == corner_count(mesh.cells.type);
  const std::string stab =
      pf.choice("stabilization", std::string(equal_order ? "pressure_laplacian" : "none"), {"pressure_laplacian", "none"});
  if (stab == "pressure_laplacian")
    perf->stabilization_modulus =
        pf.number("stabilization_modulus", rest_normal_stiffness(materials, mesh.dim), Range::positive());
  return perf;
}

}  // namespace

std::shared_ptr<const Perfusion> read_perfusion(const ConfigNode& node, const Mesh& mesh,
                                                std::vector<Material>& materials, const Registries& registries) {
  const std::vector<ConfigNode> blocks = node.is_sequence() ? node.items() : std::vector<ConfigNode>{node};
  if (blocks.empty()) node.fail("expected a perfusion block or a list of them, each with its regions");
  std::shared_ptr<const Perfusion> first;
  std::set<std::string> assigned;
  for (const auto& pf : blocks) {
    std::vector<Material*> mine;  // the materials of the block's regions (all, without `regions`)
    if (pf.has("regions")) {
      for (const auto& name : pf.child("regions").as_strings()) {
        auto it = std::find_if(materials.begin(), materials.end(), [&](const Material& m) { return m.region == name; });
        if (it == materials.end()) pf.child("regions").fail("region '" + name + "' has no material");
        if (!assigned.insert(name).second) pf.child("regions").fail("region '" + name + "' is in two perfusion blocks");
        mine.push_back(&*it);
      }
      if (mine.empty()) pf.child("regions").fail("expected a list of region names");
    } else {
      if (blocks.size() > 1) pf.fail("a list of perfusion blocks names the regions of each (regions: [NAME, ...])");
      for (auto& m : materials) mine.push_back(&m);
    }
    std::vector<Material> own;
    for (const Material* m : mine) own.push_back(*m);
    const auto perf = read_block(pf, mesh, own, registries);
    for (Material* m : mine) m->perfusion = perf;
    if (!first) first = perf;
  }
  return first;
}

}  // namespace poroheart
