#pragma once
#include <string>

namespace poroheart {

// Made before MPI_Init (PetscInitialize), ended after MPI_Finalize: a process started without a
// launcher (mpirun, mpiexec, srun) is a one-process run, and Open MPI is told to start no daemon,
// to open only its self transport, and to keep its session files in a directory of this process's
// own, removed at the end (those of killed runs at the next start). A user's own OMPI_MCA_*
// settings are kept; under a launcher nothing is changed.
class SingleProcessMpi {
 public:
  SingleProcessMpi();
  ~SingleProcessMpi();
  SingleProcessMpi(const SingleProcessMpi&) = delete;
  SingleProcessMpi& operator=(const SingleProcessMpi&) = delete;

 private:
  std::string session_directory_;  // made here, removed by the destructor; empty if none
};

}  // namespace poroheart
