#pragma once
// Uniform ("red") refinement of a mesh part (mesh/distribute.hpp), for a field that needs a finer
// mesh than the rest of the scene (electrophysiology's front): each tetrahedron into eight (Bey
// 1995: the four corner tetrahedra and the inner octahedron cut along its shortest diagonal), each
// triangle into four, through the mid-edge nodes: a quadratic cell's own (Tet10 -> 8 Tet4 on its
// ten nodes), else new nodes at the edge midpoints. Boundary facets are refined with their cells
// and keep their tags. The children of cell c are cells c k ... c k + k - 1 of the refined part
// (k = 8 or 4), on the rank that assembled c, so that a field moves between the two meshes with no
// communication.
//
// A new node is numbered after the file's nodes in the order of its edge's end ids (lower, then
// upper), so that the numbering, and checkpoints with it, do not depend on the rank count; it is
// owned by the owner of the edge's end with the lower id, whose part holds every cell around that
// end (one layer of overlap), hence every cell around the edge.
#include <mpi.h>

#include <Eigen/Dense>
#include <cstddef>
#include <utility>
#include <vector>

#include "mesh/mesh.hpp"

namespace poroheart {

struct Refinement {
  Mesh mesh;          // the refined part: the coarse part's nodes first, in their order, then the new ones
  int children = 1;   // cells of `mesh` per cell of the coarse part
  struct EdgeNode {   // a new node: the midpoint of corners a and b of this cell of the coarse part
    std::size_t cell;
    int a, b;
  };
  std::vector<EdgeNode> new_nodes;  // node coarse.X.size() + i
};

// Collective over comm. InputError (naming the mesh) for cells other than tetrahedra and triangles.
Refinement refine_uniformly(const Mesh& coarse, MPI_Comm comm);

// A field given at the coarse part's nodes, at the refined part's nodes (linear along the edges).
std::vector<double> refined_node_values(const Mesh& coarse, const Refinement& r, const std::vector<double>& values);

// The cell of `fine` (a refinement with `children` cells per coarse cell) among the children of
// coarse cell `cell` that holds reference point X, and its shape functions there (P1).
std::pair<std::size_t, Eigen::VectorXd> child_holding(const Mesh& fine, int children, std::size_t cell,
                                                     const Eigen::Vector3d& X);

}  // namespace poroheart
