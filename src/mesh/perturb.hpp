#pragma once
#include "mesh/mesh.hpp"

namespace poroheart {

// Moves every corner node that is not on a tagged boundary facet by a random vector (uniform in the
// ball of radius amount * h, h the shortest edge at the node; a fixed seed, so runs repeat), then
// puts the interior mid-side nodes of quadratic cells back at the middle of their edge (straight
// edges: a distorted, not a curved, mesh). The boundary stays in place.
void perturb_interior_nodes(Mesh& mesh, double amount, unsigned seed);

}  // namespace poroheart
