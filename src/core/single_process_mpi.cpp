#include "core/single_process_mpi.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace poroheart {

namespace {

// The session directories of runs that were killed (SIGKILL, a crash) and could not remove
// their own: poroheart-mpi-PID-* whose process no longer exists.
void remove_orphans(const std::filesystem::path& tmp) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(tmp, ec)) {
    const std::string name = entry.path().filename().string(), prefix = "poroheart-mpi-";
    if (name.rfind(prefix, 0) != 0) continue;
    const pid_t pid = static_cast<pid_t>(std::atol(name.c_str() + prefix.size()));
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) std::filesystem::remove_all(entry.path(), ec);
  }
}

}  // namespace

// Open MPI's singleton otherwise forks an orted and opens every network transport it has
// (OpenFabrics, PSM, OFI, UCX), each a dlopen of large libraries. One process needs neither:
// ess_singleton_isolated starts no daemon (it rules out MPI_Comm_spawn, which poroheart does not
// call), and pml ob1 with btl self is the transport of a rank talking to itself. Isolated
// singletons all take the same job number, hence the same session directory under the default
// base: the first of two concurrent runs to end would remove the other's MPI-IO files (its
// checkpoints' shared-file-pointer segments), so each gets a base of its own. With Gmsh out of the
// executable too, a run's start-up fell from 0.63 to 0.13 s on this machine
// (tools/bench/results/startup.md). Other MPIs ignore OMPI_MCA_* variables.
SingleProcessMpi::SingleProcessMpi() {
  for (const char* launched : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "SLURM_PROCID"})
    if (std::getenv(launched)) return;
  setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
  setenv("OMPI_MCA_pml", "ob1", 0);
  setenv("OMPI_MCA_btl", "self", 0);
  if (std::getenv("OMPI_MCA_orte_tmpdir_base")) return;
  std::error_code ec;
  const std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
  if (ec) return;
  remove_orphans(tmp);
  std::string pattern = (tmp / ("poroheart-mpi-" + std::to_string(::getpid()) + "-XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (!mkdtemp(name.data())) return;  // Open MPI's default base then
  session_directory_ = name.data();
  setenv("OMPI_MCA_orte_tmpdir_base", session_directory_.c_str(), 1);
}

SingleProcessMpi::~SingleProcessMpi() {
  if (session_directory_.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(session_directory_, ec);
}

}  // namespace poroheart
