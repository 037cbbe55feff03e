// The `perfusion` block of a scene: Darcy flow in the tissue, a pore-pressure field on the corner
// nodes, P1-P1 (stabilised) on linear cells, Taylor–Hood on quadratic ones.
#include "scene/readers.hpp"

namespace poroheart {

std::shared_ptr<const Perfusion> read_perfusion(const ConfigNode& pf, const Mesh& mesh,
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

}  // namespace poroheart
