#include "time/run_stats.hpp"

#include <mpi.h>
#include <petscsys.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

namespace poroheart {

double cpu_seconds(MPI_Comm comm) {  // user + system time of this process, summed over ranks
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  double local = ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, comm);
  return global;
}

double own_peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;
}

std::vector<double> on_each_rank(double local, MPI_Comm comm) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  std::vector<double> all(rank == 0 ? ranks : 0);
  MPI_Gather(&local, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, 0, comm);
  return all;
}

double peak_rss_mb(MPI_Comm comm) {
  double local = own_peak_rss_mb(), global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm);
  return global;
}

std::string format_duration(double s) {
  char buf[32];
  if (s < 10) std::snprintf(buf, sizeof buf, "%.1fs", s);
  else if (s < 60) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) % 3600) / 60);
  return buf;
}

namespace {
const std::chrono::steady_clock::time_point initialised_at = std::chrono::steady_clock::now();  // before main
}

// The kernel's start time of this process (/proc/self/stat field 22, clock ticks since boot), so
// that loading the shared libraries counts too; the static initialisation's time without /proc.
std::chrono::steady_clock::time_point process_start() {
  static const std::chrono::steady_clock::time_point start = [] {
    const auto now = std::chrono::steady_clock::now();
    std::ifstream stat("/proc/self/stat");
    std::string text;
    std::getline(stat, text);
    const auto name_end = text.rfind(')');  // the command name may hold spaces
    if (name_end == std::string::npos) return initialised_at;
    std::istringstream fields(text.substr(name_end + 1));
    std::string field;
    for (int i = 3; i <= 22; ++i) fields >> field;
    timespec boot{};
    if (!fields || clock_gettime(CLOCK_BOOTTIME, &boot) != 0) return initialised_at;
    const double age = static_cast<double>(boot.tv_sec) + 1e-9 * static_cast<double>(boot.tv_nsec) -
                       std::stod(field) / static_cast<double>(sysconf(_SC_CLK_TCK));
    if (!(age >= 0.0)) return initialised_at;
    return now - std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(age));
  }();
  return start;
}

}  // namespace poroheart
