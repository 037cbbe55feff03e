#include "mesh/merge_bodies.hpp"

#include <algorithm>

#include "core/errors.hpp"

namespace poroheart {
namespace {

int max_tag(const Mesh& m) {
  int t = 0;
  for (int x : m.cells.tags) t = std::max(t, x);
  for (int x : m.facets.tags) t = std::max(t, x);
  for (const auto& [name, tag] : m.region_names) t = std::max(t, tag);
  for (const auto& [name, tag] : m.surface_names) t = std::max(t, tag);
  return t;
}

}  // namespace

Mesh merge_bodies(std::vector<Body> bodies) {
  Mesh out = std::move(bodies.front().mesh);
  auto rename = [](std::map<std::string, int>& names, const std::string& prefix, int offset) {
    std::map<std::string, int> renamed;
    for (const auto& [name, tag] : names) renamed[prefix + name] = tag + offset;
    names = std::move(renamed);
  };
  rename(out.region_names, bodies.front().prefix, 0);
  rename(out.surface_names, bodies.front().prefix, 0);
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    Mesh& m = bodies[b].mesh;
    const std::string which = "mesh[" + std::to_string(b) + "] (" + m.source + ")";
    if (m.dim != out.dim || m.cells.type != out.cells.type)
      throw InputError(which + ": its cells are " + std::to_string(m.dim) + "D " +
                       std::to_string(nodes_per_cell(m.cells.type)) + "-node cells, those of mesh[0] " +
                       std::to_string(out.dim) + "D " + std::to_string(nodes_per_cell(out.cells.type)) +
                       "-node cells; the bodies of a scene need one cell type");
    const int offset = max_tag(out);
    const auto first_node = static_cast<std::int64_t>(out.X.size());
    rename(m.region_names, bodies[b].prefix, offset);
    rename(m.surface_names, bodies[b].prefix, offset);
    for (auto* names : {&m.region_names, &m.surface_names}) {
      auto& into = names == &m.region_names ? out.region_names : out.surface_names;
      for (const auto& [name, tag] : *names)
        if (!into.emplace(name, tag).second)
          throw InputError(which + ": the name '" + name + "' is in two bodies' meshes; give the bodies a prefix " +
                           "(mesh: [{..., prefix: lower_}, {..., prefix: upper_}])");
    }
    out.X.insert(out.X.end(), m.X.begin(), m.X.end());
    for (auto [into, from] : {std::pair{&out.cells, &m.cells}, std::pair{&out.facets, &m.facets}}) {
      for (auto n : from->nodes) into->nodes.push_back(n + first_node);
      for (int t : from->tags) into->tags.push_back(t + offset);
    }
    out.source += ", " + m.source;
  }
  return out;
}

}  // namespace poroheart
