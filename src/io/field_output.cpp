#include "io/field_output.hpp"

#include <cstdio>

#include "io/vtu_writer.hpp"

namespace poroheart {

FieldOutput::FieldOutput(const Scene& scene, const SolidProblem& problem)
    : scene_(scene), problem_(problem), dir_(scene.output.directory) {
  pvd_ = std::make_unique<io::PvdSeries>(dir_ / (scene.name + ".pvd"));
}

bool FieldOutput::needs_cell_fields() const {
  return scene_.output.fields.count("J") || scene_.output.fields.count("cauchy_stress");
}

std::filesystem::path FieldOutput::write(int step, double t, const std::vector<double>& U,
                                         const std::vector<double>& J, const std::vector<double>& sigma) {
  const Mesh& mesh = scene_.mesh;
  const auto& fields = scene_.output.fields;
  io::VtuPiece piece;
  piece.points = mesh.X;
  piece.cell_type = mesh.cells.type;
  piece.connectivity = mesh.cells.nodes;
  if (fields.count("region")) piece.cell_tags = mesh.cells.tags;

  std::vector<double> u, p;
  problem_.node_fields(U, u, p);
  if (fields.count("displacement")) piece.point_data.push_back({"displacement [mm]", 3, u});
  if (fields.count("pressure") && !p.empty()) piece.point_data.push_back({"pressure [kPa]", 1, p});
  if (fields.count("J")) piece.cell_data.push_back({"J", 1, J});
  if (fields.count("cauchy_stress")) piece.cell_data.push_back({"cauchy_stress [kPa]", 9, sigma});
  if (fields.count("fibers")) {
    std::vector<const Material*> by_tag;
    for (const auto& m : problem_.materials()) {
      if (static_cast<int>(by_tag.size()) <= m.tag) by_tag.resize(m.tag + 1, nullptr);
      by_tag[m.tag] = &m;
    }
    io::DataArray f{"fiber", 3, {}}, s{"sheet", 3, {}};
    for (int tag : mesh.cells.tags) {
      const FiberFrame& fr = by_tag[tag]->frame;
      f.values.insert(f.values.end(), {fr.f.x(), fr.f.y(), fr.f.z()});
      s.values.insert(s.values.end(), {fr.s.x(), fr.s.y(), fr.s.z()});
    }
    piece.cell_data.push_back(std::move(f));
    piece.cell_data.push_back(std::move(s));
  }
  char name[64];
  std::snprintf(name, sizeof name, "_%06d.vtu", step);
  const std::string file = scene_.name + name;
  io::write_vtu(dir_ / file, piece);
  pvd_->add(t, file);
  ++count_;
  return dir_ / file;
}

}  // namespace poroheart
