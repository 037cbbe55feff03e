#pragma once
// Stop requests from outside the run: a cluster scheduler's SIGTERM at its time limit (SLURM and
// PBS send SIGTERM, then SIGKILL after a grace period), Ctrl-C at a terminal (SIGINT), and
// SIGUSR1, which schedulers can send ahead of the limit (sbatch --signal) and Open MPI's mpirun
// passes on to every rank. The first of these signals is only noted: the time loop asks after
// each step and stops cleanly (checkpoint, summary.json, exit code 4). A second signal ends the
// process at once by the signal's default action; the files already on disk stay valid, since
// each is written to a temporary name and renamed.
#include <mpi.h>

#include <string>

namespace poroheart {

// Installs the handlers for SIGTERM, SIGINT and SIGUSR1 (replacing PETSc's, which abort).
void install_stop_handlers();

// The first stop signal this rank received (0: none) and how long ago, in seconds.
int stop_signal();
double seconds_since_stop_signal();

// Collective: the largest signal number any rank received (0: none).
int stop_signal_anywhere(MPI_Comm comm);
// Collective: whether some rank received a stop signal more than `grace` seconds ago (a step
// that is still running then is abandoned rather than finished).
bool stop_overdue_anywhere(MPI_Comm comm, double grace);

// "SIGTERM", "SIGINT", "SIGUSR1" (or "signal N").
std::string signal_name(int signal);

}  // namespace poroheart
