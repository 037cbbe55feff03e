#pragma once
// Values per node of a distributed mesh (mesh/distribute.hpp) made the same on every rank that
// holds the node: each node has one owner (mesh.node_owner) and copies on the ranks whose cells
// also touch it; the owner's value is sent to the copies (a PetscSF over the nodes: roots are the
// nodes a rank owns, leaves its copies of other ranks' nodes).
#include <petscsf.h>

#include <vector>

#include "core/petsc_handle.hpp"
#include "mesh/mesh.hpp"

namespace poroheart {

class NodeExchange {
 public:
  NodeExchange(const Mesh& mesh, MPI_Comm comm);  // collective

  // values[n * width + k] for every node n of this rank: each copy takes its owner's value.
  // Collective.
  void to_copies(std::vector<double>& values, int width = 1) const;
  void to_copies(std::vector<PetscInt>& values, int width = 1) const;

 private:
  void exchange(void* values, std::size_t bytes, MPI_Datatype type, int width) const;
  PetscHandle<PetscSF> sf_;
};

}  // namespace poroheart
