#pragma once
// The VTU/PVD series of a run: one VTU per output step and the .pvd index ParaView opens.
#include <filesystem>
#include <memory>
#include <string>

#include "io/pvd_series.hpp"
#include "physics/solid_problem.hpp"
#include "scene/scene.hpp"

namespace poroheart {

class FieldOutput {
 public:
  FieldOutput(const Scene& scene, const SolidProblem& problem);
  // Writes the fields the scene asks for: U is the full (gathered) solution, J and sigma the
  // cell fields of SolidProblem::cell_fields (empty when not asked for). Returns the file.
  std::filesystem::path write(int step, double t, const std::vector<double>& U, const std::vector<double>& J,
                              const std::vector<double>& sigma);
  // Whether write() needs the cell fields.
  bool needs_cell_fields() const;

 private:
  const Scene& scene_;
  const SolidProblem& problem_;
  std::filesystem::path dir_;
  std::unique_ptr<io::PvdSeries> pvd_;
  int count_ = 0;
};

}  // namespace poroheart
