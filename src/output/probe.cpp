#include "output/probe.hpp"

#include <sstream>

#include "core/errors.hpp"
#include "fem/locate_point.hpp"
#include "mesh/topology.hpp"

namespace poroheart {

ProbePoint read_probe_point(const ConfigNode& block, const ProbeScene& scene, const std::string& probe) {
  ProbePoint p;
  const ConfigNode point = block.child("point");
  const auto v = point.as_numbers(static_cast<std::size_t>(scene.mesh.dim));
  p.X = Vec3(v[0], v[1], scene.mesh.dim == 3 ? v[2] : 0.0);
  const LocatedPoint at = locate_point(scene.mesh, p.X, scene.comm);
  p.here = at.here;
  p.cell = at.cell;
  p.N = at.N;
  if (!at.found) {
    std::ostringstream s;
    s << "probe '" << probe << "': the point (" << p.X.x() << ", " << p.X.y() << ", " << p.X.z()
      << ") is not inside the mesh " << scene.mesh_file;
    point.fail(s.str());
  }
  return p;
}

double ProbeInputs::sum(double local) const {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, comm);
  return global;
}

Vec3 ProbeInputs::sum(const Vec3& local) const {
  Vec3 global;
  MPI_Allreduce(local.data(), global.data(), 3, MPI_DOUBLE, MPI_SUM, comm);
  return global;
}

double ProbeInputs::max(double local) const {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm);
  return global;
}

double ProbeInputs::min(double local) const {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MIN, comm);
  return global;
}

int read_probe_surface(const ConfigNode& block, const Mesh& mesh) {
  const std::string surface = block.string("surface");
  try {
    return surface_tag(mesh, surface);
  } catch (const InputError& e) {
    block.child("surface").fail(e.what());
  }
  return -1;
}

}  // namespace poroheart
