#include "mesh/node_exchange.hpp"

#include <cstring>

#include "core/petsc_error.hpp"

namespace poroheart {

NodeExchange::NodeExchange(const Mesh& mesh, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::vector<PetscInt> leaves;
  std::vector<PetscSFNode> owners;
  for (std::size_t n = 0; n < mesh.X.size(); ++n)
    if (mesh.node_owner[n] != rank) {
      leaves.push_back(static_cast<PetscInt>(n));
      owners.push_back({mesh.node_owner[n], static_cast<PetscInt>(mesh.owner_index[n])});
    }
  PH_PETSC(PetscSFCreate(comm, sf_.out()));
  PH_PETSC(PetscSFSetGraph(sf_, static_cast<PetscInt>(mesh.X.size()), static_cast<PetscInt>(leaves.size()),
                           leaves.data(), PETSC_COPY_VALUES, owners.data(), PETSC_COPY_VALUES));
  PH_PETSC(PetscSFSetUp(sf_));
}

void NodeExchange::exchange(void* values, std::size_t bytes, MPI_Datatype type, int width) const {
  MPI_Datatype unit;  // one node's values
  MPI_Type_contiguous(width, type, &unit);
  MPI_Type_commit(&unit);
  std::vector<char> roots(bytes);  // the owners' values, read while the copies are written
  std::memcpy(roots.data(), values, bytes);
  PH_PETSC(PetscSFBcastBegin(sf_, unit, roots.data(), values, MPI_REPLACE));
  PH_PETSC(PetscSFBcastEnd(sf_, unit, roots.data(), values, MPI_REPLACE));
  MPI_Type_free(&unit);
}

void NodeExchange::to_copies(std::vector<double>& values, int width) const {
  exchange(values.data(), values.size() * sizeof(double), MPI_DOUBLE, width);
}

void NodeExchange::to_copies(std::vector<PetscInt>& values, int width) const {
  exchange(values.data(), values.size() * sizeof(PetscInt), MPIU_INT, width);
}

}  // namespace poroheart
