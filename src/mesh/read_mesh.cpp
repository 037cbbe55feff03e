#include "mesh/read_mesh.hpp"

#include <gmsh.h>
#include <unistd.h>

#include <algorithm>
#include <sstream>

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

void generate_mesh(const std::filesystem::path& geo, const std::map<std::string, double>& parameters, int order,
                   const std::filesystem::path& out) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(geo, ec)) throw InputError(geo.string() + ": Gmsh script not found");
  if (std::filesystem::exists(out, ec) &&
      std::filesystem::last_write_time(out, ec) > std::filesystem::last_write_time(geo, ec))
    return;
  std::vector<std::string> args = {"poroheart", "-setnumber", "order", std::to_string(order)};
  for (const auto& [name, value] : parameters) {
    std::ostringstream v;
    v.precision(17);
    v << value;
    args.insert(args.end(), {"-setnumber", name, v.str()});
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::filesystem::create_directories(out.parent_path(), ec);
  // A name of this process's own: two runs (parallel tests) may mesh the same script at once;
  // the rename below is atomic, so either finished file is whole.
  const std::filesystem::path tmp = out.string() + ".tmp" + std::to_string(::getpid()) + ".msh";
  try {
    gmsh::initialize(static_cast<int>(argv.size()), argv.data(), false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::logger::start();
    gmsh::open(geo.string());
    int dim = 3;
    std::vector<std::pair<int, int>> volumes;
    gmsh::model::getEntities(volumes, 3);
    if (volumes.empty()) dim = 2;
    gmsh::model::mesh::generate(dim);
    if (order > 1) gmsh::model::mesh::setOrder(order);
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::write(tmp.string());
    gmsh::finalize();
  } catch (...) {
    // The first error Gmsh logged says why (e.g. "'x.geo', line 3: syntax error (;)").
    std::string why;
    try {
      std::vector<std::string> log;
      gmsh::logger::get(log);
      for (const auto& line : log)
        if (line.rfind("Error", 0) == 0) {
          why = line.substr(std::min(line.find(':') + 1, line.size()));
          why.erase(0, why.find_first_not_of(" \t"));
          break;
        }
    } catch (...) {
    }
    gmsh::finalize();
    throw InputError(geo.string() + ": Gmsh could not mesh this script" + (why.empty() ? "" : ": " + why));
  }
  std::filesystem::rename(tmp, out, ec);
  if (ec) throw InputError(out.string() + ": cannot write the generated mesh: " + ec.message());
}

}  // namespace poroheart
