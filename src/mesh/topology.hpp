#pragma once
// What the solver needs to know about a mesh beyond its arrays: which cell each boundary facet
// belongs to, facets oriented with their normal pointing out of the domain, node sets of
// surfaces, and a check that the mesh is usable (tags exist, no inverted cells).
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace poroheart {

struct Topology {
  std::vector<std::int64_t> facet_cell;            // the domain cell each facet bounds
  std::vector<std::int64_t> node_cell_offsets;     // CSR: cells around node n are
  std::vector<std::int64_t> node_cells;            //   node_cells[offsets[n] .. offsets[n+1])
};

// Builds the topology and orients every facet outward (reorders mesh.facets in place).
// Throws InputError naming mesh.source if a facet is not a face of any cell.
Topology build_topology(Mesh& mesh);

// Facet tag of a named surface, or InputError listing the known surface names.
int surface_tag(const Mesh& mesh, const std::string& name);
int region_tag(const Mesh& mesh, const std::string& name);

// All nodes (corners and mid-side) of the facets with `tag`, sorted and unique.
std::vector<std::int64_t> surface_nodes(const Mesh& mesh, int tag);

// Centroid of the corners of cell i.
Eigen::Vector3d cell_centroid(const Mesh& mesh, std::size_t i);

}  // namespace poroheart
