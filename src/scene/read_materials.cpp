// The `solid`, `verification` and `materials` blocks of a scene.
#include <algorithm>
#include <set>

#include "core/errors.hpp"
#include "mesh/topology.hpp"
#include "scene/readers.hpp"

namespace poroheart {

void read_solid(const std::optional<ConfigNode>& solid, const Mesh& mesh, SolidOptions& options) {
  const std::string formulation =
      solid ? solid->choice("formulation", "displacement", {"displacement", "mixed"}) : "displacement";
  options.mixed = formulation == "mixed";
  const CellType type = mesh.cells.type;
  if (solid && solid->has("stabilization_modulus") && !(options.mixed && linear_type(type) == type))
    solid->child("stabilization_modulus")
        .fail("the pressure projection's modulus belongs to the mixed formulation on linear cells (Tet4, Tri3, "
              "Hex8, Quad4); Taylor-Hood needs none");
  options.inertia = solid && solid->choice("dynamics", "quasi_static", {"quasi_static", "inertia"}) == "inertia";
  if (solid && solid->has("body_force"))
    options.sources.body_force = read_expressions(solid->child("body_force"), mesh.dim, "the body force (kPa/mm)");
}

VerificationSpec read_verification(const ConfigNode& v, std::shared_ptr<const AnalyticSolution>& analytic) {
  VerificationSpec spec;
  spec.solution = v.choice("solution", std::string("terzaghi"), {"terzaghi", "mandel"});
  for (const auto& key : analytic_parameters(spec.solution))
    if (v.has(key)) spec.parameters[key] = v.number(key);
  try {
    analytic = make_analytic_solution(spec);
  } catch (const InputError& e) {
    v.fail(e.what());
  }
  return spec;
}

std::vector<Material> read_materials(const ConfigNode& node, const Mesh& mesh, const Registries& registries,
                                     MPI_Comm comm) {
  std::vector<Material> materials;
  std::set<int> covered;
  for (const auto& m : node.items()) {
    // `region: NAME`, or `region: [NAME, ...]` for one material over several regions (each keeps
    // its own activation state).
    const ConfigNode region = m.child("region");
    const std::vector<std::string> regions = region.is_sequence() ? region.as_strings()
                                                                  : std::vector<std::string>{region.as_string()};
    if (regions.empty()) region.fail("expected a region name or a list of region names");
    Material mat;
    mat.density = m.number("density", 0.0, Range::non_negative());
    if (auto f = m.optional_child("fibers")) mat.frame = read_frame(*f);
    if (auto a = m.optional_child("activation")) {
      mat.activation = registries.activation.create(*a);
      mat.activation_name = a->string("type");
    }
    for (const auto& part : m.child("tissue").items()) {
      mat.parts.emplace_back(registries.tissue.create(part), part.string("type"));
    }
    if (mat.parts.empty()) m.child("tissue").fail("expected at least one tissue model");
    for (const auto& name : regions) {
      mat.region = name;
      try {
        mat.tag = region_tag(mesh, name);
      } catch (const InputError& e) {
        region.fail(e.what());
      }
      if (!covered.insert(mat.tag).second) region.fail("region '" + name + "' has two materials");
      materials.push_back(mat);
    }
  }
  for (const auto& [name, tag] : mesh.region_names) {
    if (covered.count(tag)) continue;
    long long cells = std::count(mesh.cells.tags.begin(), mesh.cells.tags.end(), tag);
    MPI_Allreduce(MPI_IN_PLACE, &cells, 1, MPI_LONG_LONG, MPI_SUM, comm);  // the region's cells on all ranks
    if (cells > 0) node.fail("region '" + name + "' of the mesh has no material");
  }
  return materials;
}

}  // namespace poroheart
