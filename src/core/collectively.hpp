#pragma once
// Error handling across MPI ranks for work that each rank does on its own part of the mesh.
#include <mpi.h>
#include <petscsys.h>

#include <string>

#include "core/errors.hpp"

namespace poroheart {

// Runs f on every rank of comm. An InputError or SolveError on some ranks is thrown on all of
// them, with the message of the lowest of those ranks, so that none waits for the others in a
// collective call.
template <class F>
void collectively(MPI_Comm comm, F&& f) {
  int code = 0;  // 1: InputError, 2: SolveError
  std::string message;
  try {
    f();
  } catch (const InputError& e) {
    code = 1;
    message = e.what();
  } catch (const SolveError& e) {
    code = 2;
    message = e.what();
  }
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  int first = code ? rank : ranks;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == ranks) return;
  int size = static_cast<int>(message.size());
  MPI_Bcast(&code, 1, MPI_INT, first, comm);
  MPI_Bcast(&size, 1, MPI_INT, first, comm);
  message.resize(static_cast<std::size_t>(size));
  MPI_Bcast(message.data(), size, MPI_CHAR, first, comm);
  if (code == 1) throw InputError(message);
  throw SolveError(message);
}

}  // namespace poroheart
