#pragma once
// The VTU/PVD series of a run: per output step one VTU (one rank) or one VTU piece per rank
// plus a .pvtu index (several ranks), and the .pvd time index ParaView opens. Each rank writes
// the cells it assembles, so no rank ever holds the whole solution for output. Collective.
#include <filesystem>
#include <memory>
#include <string>

#include "coupling/contact_problem.hpp"
#include "coupling/tied_problem.hpp"
#include "io/pvd_series.hpp"
#include "io/vtu_writer.hpp"
#include "physics/monodomain.hpp"
#include "physics/solid_problem.hpp"
#include "output/output_options.hpp"

namespace poroheart {

class FieldOutput {
 public:
  // Either may be null (no mechanics, no electrophysiology); not both. resume_at >= 0: a restart,
  // the existing .pvd index is continued from its entries up to that time.
  // tying: the bodies' interfaces, for their multipliers; contact: the bodies' contact, for its
  // pressure, gap and active set (null: none).
  FieldOutput(std::string name, const Mesh& mesh, const OutputOptions& options, SolidProblem* problem,
              const Monodomain* ep, double resume_at = -1.0, TiedProblem* tying = nullptr,
              ContactProblem* contact = nullptr);
  // Writes the fields the scene asks for at step/time t (all ranks call it); U is the solid's
  // solution (unused without mechanics).
  void write(int step, double t, Vec U);

 private:
  void write_mechanics(double t, Vec U, io::VtuPiece& piece);
  void write_multipliers(double t, Vec U, io::VtuPiece& piece);
  void write_contact(Vec U, io::VtuPiece& piece);
  std::string name_;
  const Mesh& mesh_;
  const OutputOptions& options_;
  SolidProblem* problem_;
  const Monodomain* ep_;
  TiedProblem* tying_;
  ContactProblem* contact_;
  const DofLayout& dofs_;
  std::filesystem::path dir_;
  std::unique_ptr<io::PvdSeries> pvd_;        // rank 0
  std::vector<std::int64_t> nodes_;           // nodes of this rank's cells (sorted)
  std::vector<std::int64_t> connectivity_;    // this rank's cells, in piece-local node numbers
};

}  // namespace poroheart
