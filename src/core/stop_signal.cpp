#include "core/stop_signal.hpp"

#include <csignal>
#include <ctime>

namespace poroheart {
namespace {

// Written by the handler only: a signal number and a CLOCK_MONOTONIC time in nanoseconds, both
// of lock-free types (async-signal-safe).
volatile std::sig_atomic_t received = 0;
volatile long long received_at_ns = 0;

long long monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe (POSIX)
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

extern "C" void on_stop_signal(int sig) {
  if (received != 0) {  // the second signal: its default action, at once
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  received_at_ns = monotonic_ns();
  received = sig;
}

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // interrupted reads and writes resume instead of failing
  for (int sig : {SIGTERM, SIGINT, SIGUSR1}) sigaction(sig, &action, nullptr);
}

int stop_signal() { return received; }

double seconds_since_stop_signal() { return received ? 1e-9 * static_cast<double>(monotonic_ns() - received_at_ns) : 0.0; }

int stop_signal_anywhere(MPI_Comm comm) {
  int sig = stop_signal();
  MPI_Allreduce(MPI_IN_PLACE, &sig, 1, MPI_INT, MPI_MAX, comm);
  return sig;
}

bool stop_overdue_anywhere(MPI_Comm comm, double grace) {
  int overdue = stop_signal() != 0 && seconds_since_stop_signal() > grace;
  MPI_Allreduce(MPI_IN_PLACE, &overdue, 1, MPI_INT, MPI_MAX, comm);
  return overdue;
}

std::string signal_name(int signal) {
  switch (signal) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGUSR1: return "SIGUSR1";
    default: return "signal " + std::to_string(signal);
  }
}

}  // namespace poroheart
