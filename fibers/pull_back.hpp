#pragma once
// Fibers given on an imaged (loaded) geometry, carried to a reference that maps onto it (the
// unloaded one, scene/unloading.hpp). A material direction a_0 of the reference points along
// F a_0 in the imaged geometry, F = Grad_X x_img, so the frame (f, s) seen there is, in the
// reference, f_0 ~ F^-1 f and s_0 ~ F^-1 s, made orthonormal (f first; n_0 = f_0 x s_0).
// Cell frames take F at the cell's centre, node frames the mean of F over the node's cells; a
// rule (a function of the reference point) stays as it is.
#include <Eigen/Dense>
#include <vector>

#include "fibers/fiber_field.hpp"
#include "mesh/node_exchange.hpp"

namespace poroheart {

// reference: this rank's part (the positions X); imaged: the imaged position of each of its
// nodes; nodes: the part's node exchange (node frames are complete at their owners). Collective.
FiberField pulled_back_fibers(const FiberField& field, const Mesh& reference, const std::vector<Eigen::Vector3d>& imaged,
                              const NodeExchange& nodes);

}  // namespace poroheart
