#include "mesh/mesh.hpp"

#include <numeric>

namespace poroheart {

void keep_whole(Mesh& mesh) {
  mesh.global_nodes = static_cast<std::int64_t>(mesh.X.size());
  mesh.global_cells = static_cast<std::int64_t>(mesh.cells.size());
  mesh.global_node.resize(mesh.X.size());
  std::iota(mesh.global_node.begin(), mesh.global_node.end(), 0);
  mesh.owner_index = mesh.global_node;
  mesh.global_cell.resize(mesh.cells.size());
  std::iota(mesh.global_cell.begin(), mesh.global_cell.end(), 0);
  mesh.cell_rank.assign(mesh.cells.size(), 0);
  mesh.node_owner.assign(mesh.X.size(), 0);
}

}  // namespace poroheart
