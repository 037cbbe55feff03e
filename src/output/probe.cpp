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
  if (!locate_point(scene.mesh, p.X, p.cell, p.N)) {
    std::ostringstream s;
    s << "probe '" << probe << "': the point (" << p.X.x() << ", " << p.X.y() << ", " << p.X.z()
      << ") is not inside the mesh " << scene.mesh_file;
    point.fail(s.str());
  }
  return p;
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
