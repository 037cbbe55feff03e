#pragma once
// Several bodies, each meshed on its own, as one mesh that shares no nodes between them (the
// bodies of a tied scene, coupling/tied_problem.hpp): nodes, cells and facets appended, each
// body's tags moved past the tags of the bodies before it, and its region and surface names
// prefixed (so that two bodies from one Gmsh script keep apart). Before distribution (rank 0).
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace poroheart {

struct Body {
  Mesh mesh;
  std::string prefix;  // put before each of its region and surface names
};

// InputError (naming the body by its index and its mesh's source) if the bodies differ in
// dimension or cell type, or if two of them bring the same region or surface name.
Mesh merge_bodies(std::vector<Body> bodies);

}  // namespace poroheart
