#include "output/field_output.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "core/collectively.hpp"
#include "core/errors.hpp"
#include "io/pvtu_writer.hpp"
#include "io/vtu_writer.hpp"
#include "output/solid_fields.hpp"

namespace poroheart {

FieldOutput::FieldOutput(std::string name, const Mesh& mesh, const OutputOptions& options, SolidProblem* problem,
                         const Monodomain* ep, double resume_at, TiedProblem* tying, ContactProblem* contact)
    : name_(std::move(name)), mesh_(mesh), options_(options), problem_(problem), ep_(ep), tying_(tying), contact_(contact),
      dofs_(problem ? problem->dofs() : ep->dofs()), dir_(options.directory) {
  const auto& my_cells = dofs_.my_cells;
  for (auto c : my_cells)
    for (auto n : mesh.cells.cell(c)) nodes_.push_back(n);
  std::sort(nodes_.begin(), nodes_.end());
  nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
  for (auto c : my_cells)
    for (auto n : mesh.cells.cell(c))
      connectivity_.push_back(std::lower_bound(nodes_.begin(), nodes_.end(), n) - nodes_.begin());
  collectively(dofs_.comm, [&] {  // rank 0 writes the index
    if (dofs_.rank != 0) return;
    const auto file = dir_ / (name_ + ".pvd");
    pvd_ = resume_at >= 0.0 ? std::make_unique<io::PvdSeries>(file, resume_at) : std::make_unique<io::PvdSeries>(file);
  });
}

void FieldOutput::write_mechanics(double t, Vec U, io::VtuPiece& piece) {
  const auto& fields = options_.fields;
  std::vector<double> u, p;
  node_fields(*problem_, U, nodes_, u, p);
  if (fields.count("displacement")) piece.point_data.push_back({"displacement [mm]", 3, u});
  if (fields.count("pressure") && !p.empty()) piece.point_data.push_back({"pressure [kPa]", 1, p});
  if (fields.count("J")) piece.cell_data.push_back({"J", 1, volume_ratios(*problem_, U)});
  if (fields.count("cauchy_stress"))
    piece.cell_data.push_back({"cauchy_stress [kPa]", 9, cauchy_stresses(*problem_, U, t)});
  if (fields.count("porosity") || fields.count("fluid_content") || fields.count("darcy_flux")) {
    std::vector<double> phi, content, flux;
    perfusion_fields(*problem_, U, phi, content, flux);
    if (fields.count("porosity")) piece.cell_data.push_back({"porosity", 1, phi});
    if (fields.count("fluid_content")) piece.cell_data.push_back({"fluid_content J*phi", 1, content});
    if (fields.count("darcy_flux")) piece.cell_data.push_back({"darcy_flux [mm/s]", 3, flux});
  }
  if (fields.count("interface_traction") && tying_) write_multipliers(t, U, piece);
  if (fields.count("contact") && contact_) write_contact(U, piece);
  // The materials' activation, or a tension model at the quadrature points (per cell).
  if (fields.count("active_tension") && (!ep_ || ep_->options().tension_at_points))
    piece.cell_data.push_back({"active_tension [kPa]", 1, active_tensions(*problem_)});
  if (fields.count("fibers")) {  // per cell: the mean frame over its quadrature points
    io::DataArray f{"fiber", 3, {}}, s{"sheet", 3, {}}, n{"normal", 3, {}};
    for (const FiberFrame& fr : cell_frames(*problem_)) {
      f.values.insert(f.values.end(), {fr.f.x(), fr.f.y(), fr.f.z()});
      s.values.insert(s.values.end(), {fr.s.x(), fr.s.y(), fr.s.z()});
      n.values.insert(n.values.end(), {fr.n.x(), fr.n.y(), fr.n.z()});
    }
    piece.cell_data.push_back(std::move(f));
    piece.cell_data.push_back(std::move(s));
    piece.cell_data.push_back(std::move(n));
  }
}

// The interfaces' multipliers at the slave nodes (zero elsewhere): the traction the master side
// exerts and, where the pore pressure is tied, the fluid volume per area entering over the step.
void FieldOutput::write_multipliers(double t, Vec U, io::VtuPiece& piece) {
  PetscHandle<Vec> lambda;
  lambda.reset(problem_->create_vector());
  tying_->multipliers(U, t, lambda);
  const bool flux = std::any_of(tying_->interfaces().begin(), tying_->interfaces().end(),
                                [](const TieInterface& i) { return i.pressure; });
  std::vector<double> traction, volume;
  {
    const SolidProblem::LocalValues values(*problem_, lambda);
    for (auto n : nodes_) {
      for (int k = 0; k < 3; ++k) traction.push_back(k < dofs_.ncomp ? values(dofs_.u_dof[n] + k) : 0.0);
      if (flux) volume.push_back(dofs_.p_dof[n] >= 0 ? values(dofs_.p_dof[n]) : 0.0);
    }
  }
  piece.point_data.push_back({"interface_traction [kPa]", 3, traction});
  if (flux) piece.point_data.push_back({"interface_flux [mm]", 1, volume});
}

// The contact at the slave nodes (zero elsewhere): its pressure lambda_j, the normal gap g^_j
// and whether the node is in contact.
void FieldOutput::write_contact(Vec U, io::VtuPiece& piece) {
  const ContactState s = contact_->state(U);
  std::map<std::int64_t, std::size_t> slave;
  for (std::size_t j = 0; j < s.node.size(); ++j) slave[s.node[j]] = j;
  std::vector<double> pressure, gap, active;
  for (auto n : nodes_) {
    const auto at = slave.find(mesh_.global_node[n]);
    const bool on = at != slave.end();
    pressure.push_back(on ? s.pressure[at->second] : 0.0);
    gap.push_back(on ? s.gap[at->second] : 0.0);
    active.push_back(on && s.active[at->second] ? 1.0 : 0.0);
  }
  piece.point_data.push_back({"contact_pressure [kPa]", 1, pressure});
  piece.point_data.push_back({"contact_gap [mm]", 1, gap});
  piece.point_data.push_back({"contact_active", 1, active});
}

void FieldOutput::write(int step, double t, Vec U) {
  const Mesh& mesh = mesh_;
  const auto& fields = options_.fields;
  const DofLayout& d = dofs_;
  io::VtuPiece piece;
  for (auto n : nodes_) piece.points.push_back(mesh.X[n]);
  piece.cell_type = mesh.cells.type;
  piece.connectivity = connectivity_;
  if (fields.count("region"))
    for (auto c : d.my_cells) piece.cell_tags.push_back(mesh.cells.tags[c]);

  if (ep_) {
    std::vector<double> V, at, Ta;
    ep_->node_fields(nodes_, V, at, Ta);
    if (fields.count("potential")) piece.point_data.push_back({"potential [mV]", 1, V});
    if (fields.count("activation_time")) piece.point_data.push_back({"activation_time [s]", 1, at});
    if (fields.count("active_tension") && !ep_->options().tension_at_points) piece.point_data.push_back({"active_tension [kPa]", 1, Ta});
  }
  if (problem_) write_mechanics(t, U, piece);

  char stem[64];
  std::snprintf(stem, sizeof stem, "_%06d", step);
  const std::string base = name_ + stem;
  const std::string file = d.ranks == 1 ? base + ".vtu" : base + "_p" + std::to_string(d.rank) + ".vtu";
  // A failure on one rank must stop all of them (no rank may wait for another forever).
  std::string error;
  try {
    io::write_vtu(dir_ / file, piece, options_.compression);
  } catch (const std::exception& e) {
    error = e.what();
  }
  int failed = !error.empty(), any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, dofs_.comm);
  if (any) throw InputError(error.empty() ? "writing the output of another rank failed" : error);
  if (d.rank != 0) return;
  if (d.ranks == 1) {
    pvd_->add(t, file);
    return;
  }
  std::vector<std::string> pieces;
  for (int r = 0; r < d.ranks; ++r) pieces.push_back(base + "_p" + std::to_string(r) + ".vtu");
  io::write_pvtu(dir_ / (base + ".pvtu"), piece, pieces);
  pvd_->add(t, base + ".pvtu");
}

}  // namespace poroheart
