// The `interfaces` block of a scene: bodies tied on surfaces that do not share nodes
// (coupling/tied_problem.hpp), or in frictionless contact (coupling/contact_problem.hpp), by
// dual mortar:
//   interfaces:
//     - {name: glue, kind: tie, slave: porous_top, master: solid_bottom}
//       # pore_pressure: continuous (both sides porous: p tied, the normal flux conserved; the
//       # default there) or impervious (no flux through the interface; the default otherwise)
//     - {name: press, kind: contact, slave: porous_top, master: punch_bottom}
//       # fluid: impervious (default) or drained_when_open (p = 0 at the open slave nodes);
//       # c: the complementarity parameter (kPa/mm, default 1000)
#include <set>

#include "mesh/topology.hpp"
#include "scene/readers.hpp"

namespace poroheart {
namespace {

// Whether the cells behind the facets of surface `tag` are porous (collective).
bool porous_side(const Scene& scene, const Topology& topo, int tag, MPI_Comm comm) {
  const Mesh& mesh = scene.mesh;
  std::vector<const Material*> of_tag;
  for (const auto& m : scene.materials) {
    if (m.tag >= static_cast<int>(of_tag.size())) of_tag.resize(m.tag + 1, nullptr);
    of_tag[m.tag] = &m;
  }
  int porous = 0;
  for (std::size_t k = 0; k < mesh.facets.size(); ++k) {
    if (mesh.facets.tags[k] != tag) continue;
    const int cell_tag = mesh.cells.tags[static_cast<std::size_t>(topo.facet_cell[k])];
    if (cell_tag < static_cast<int>(of_tag.size()) && of_tag[cell_tag] && of_tag[cell_tag]->perfusion) porous = 1;
  }
  MPI_Allreduce(MPI_IN_PLACE, &porous, 1, MPI_INT, MPI_MAX, comm);
  return porous != 0;
}

}  // namespace

std::vector<TieInterface> read_interfaces(const ConfigNode& node, Scene& scene, MPI_Comm comm) {
  if (!scene.mechanics) node.fail("interfaces tie bodies of a solid: the scene needs materials");
  if (!node.is_sequence()) node.fail("expected a list of interfaces: [{name, kind: tie, slave, master}, ...]");
  const Topology topo = build_topology(scene.mesh);
  std::vector<TieInterface> ties;
  std::set<std::string> names;
  for (const auto& item : node.items()) {
    TieInterface tie;
    tie.name = item.string("name");
    if (!names.insert(tie.name).second) item.child("name").fail("a second interface named '" + tie.name + "'");
    const std::string kind = item.choice("kind", std::string("tie"), {"tie", "contact"});
    tie.slave = item.string("slave");
    tie.master = item.string("master");
    for (auto [key, surface, tag] : {std::tuple{"slave", tie.slave, &tie.slave_tag},
                                     std::tuple{"master", tie.master, &tie.master_tag}}) {
      try {
        *tag = surface_tag(scene.mesh, surface);
      } catch (const InputError& e) {
        item.child(key).fail(e.what());
      }
    }
    if (tie.slave_tag == tie.master_tag) item.child("master").fail("the master surface is the slave surface");
    if (kind == "contact") {
      if (scene.contact) item.fail("a second contact interface: one per scene is supported yet");
      if (scene.mesh.dim != 2 || scene.mesh.facets.type != CellType::Line2)
        item.child("kind").fail("contact is supported on 2D meshes of linear cells (Line2 facets) yet; this mesh's facets are " +
                                std::string(cell_name(scene.mesh.facets.type)));
      ContactInterface c{tie.name, tie.slave, tie.master, tie.slave_tag, tie.master_tag};
      c.c = item.number("c", 1.0e3, Range::positive());
      const std::string fluid = item.choice("fluid", std::string("impervious"), {"impervious", "drained_when_open"});
      c.drained_when_open = fluid == "drained_when_open";
      if (c.drained_when_open && !porous_side(scene, topo, tie.slave_tag, comm))
        item.child("fluid").fail("drained_when_open sets the pore pressure of the slave surface, but the slave surface '" +
                                 tie.slave + "' bounds a body without perfusion");
      scene.contact = c;
      continue;
    }
    const bool slave_porous = porous_side(scene, topo, tie.slave_tag, comm);
    const bool master_porous = porous_side(scene, topo, tie.master_tag, comm);
    const std::string fluid = item.choice("pore_pressure", std::string(slave_porous && master_porous ? "continuous" : "impervious"),
                                          {"continuous", "impervious"});
    tie.pressure = fluid == "continuous";
    if (tie.pressure && !(slave_porous && master_porous))
      item.child("pore_pressure")
          .fail("a continuous pore pressure ties two porous bodies, but the " +
                std::string(slave_porous ? "master" : "slave") + " surface '" +
                (slave_porous ? tie.master : tie.slave) + "' bounds a body without perfusion");
    ties.push_back(tie);
  }
  if (scene.circulation) node.fail("interfaces and a circulation in one scene are not supported yet");
  if (scene.contact && !ties.empty()) node.fail("a tie and a contact in one scene are not supported yet");
  return ties;
}

}  // namespace poroheart
