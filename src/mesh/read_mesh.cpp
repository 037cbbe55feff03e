#include "mesh/read_mesh.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "mesh/carp_reader.hpp"
#include "mesh/gmsh_reader.hpp"
#include "mesh/vtu_reader.hpp"

namespace poroheart {

Mesh read_mesh(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(file.string() + ": mesh file not found");
  const std::string ext = file.extension().string();
  if (ext == ".msh") return read_gmsh(file.string());
  if (ext == ".vtu") return read_vtu_mesh(file.string());
  if (ext == ".pts") return read_carp_mesh(file, {});
  throw InputError(file.string() + ": unknown mesh format '" + ext +
                   "'; expected .msh (Gmsh), .vtu (VTK) or .pts (openCARP, with its .elem)");
}

namespace {

// Runs `gmsh` with `args`, its output into `log`; its exit status (-1: it could not be started).
int run_gmsh(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gmsh", &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The first error in Gmsh's log, e.g. "'x.geo', line 3: syntax error (;)" from the line
// "Error   : 'x.geo', line 3: syntax error (;)".
std::string first_error(const std::filesystem::path& log) {
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("Error", 0) == 0) {
      std::string why = line.substr(std::min(line.find(':') + 1, line.size()));
      why.erase(0, why.find_first_not_of(" \t"));
      return why;
    }
  return {};
}

}  // namespace

// Gmsh runs as its own process (Debian's gmsh command): the library loaded its shared libraries
// (OpenCASCADE, FLTK, X11: 205 -> 142 without them, tools/bench/results/startup.md) into every run
// to mesh a script once (the file is kept); a crash or exit inside Gmsh stays Gmsh's.
void generate_mesh(const std::filesystem::path& geo, const std::map<std::string, double>& parameters, int order,
                   const std::filesystem::path& out) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(geo, ec)) throw InputError(geo.string() + ": Gmsh script not found");
  if (std::filesystem::exists(out, ec) &&
      std::filesystem::last_write_time(out, ec) > std::filesystem::last_write_time(geo, ec))
    return;
  std::filesystem::create_directories(out.parent_path(), ec);
  // A name of this process's own: two runs (parallel tests) may mesh the same script at once;
  // the rename below is atomic, so either finished file is whole.
  const std::string tmp = out.string() + ".tmp" + std::to_string(::getpid());
  const std::filesystem::path mesh = tmp + ".msh", log = tmp + ".log";
  // -3 meshes a script without volumes in 2D; -order raises the order after meshing.
  std::vector<std::string> args = {"gmsh", geo.string(), "-3", "-order", std::to_string(order), "-format", "msh41",
                                   "-nt", "1", "-o", mesh.string(), "-setnumber", "order", std::to_string(order)};
  for (const auto& [name, value] : parameters) {
    std::ostringstream v;
    v.precision(17);
    v << value;
    args.insert(args.end(), {"-setnumber", name, v.str()});
  }
  const int status = run_gmsh(args, log);
  const std::string why = status == 0 ? std::string() : first_error(log);
  std::filesystem::remove(log, ec);
  if (status == -1)
    throw InputError(geo.string() + ": cannot run the gmsh command to mesh this script (Debian package gmsh, "
                     "installed by tools/install-deps.sh)");
  if (status != 0) {
    std::filesystem::remove(mesh, ec);
    throw InputError(geo.string() + ": Gmsh could not mesh this script" + (why.empty() ? "" : ": " + why));
  }
  std::filesystem::rename(mesh, out, ec);
  if (ec) throw InputError(out.string() + ": cannot write the generated mesh: " + ec.message());
}

}  // namespace poroheart
