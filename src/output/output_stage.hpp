#pragma once
// The output stage: at every accepted step (and the initial state) the probes (probes.csv,
// written by rank 0), every `output.every` steps the VTU/PVD fields, and, for a verification
// scene, the space–time error of the pressure against the analytic solution.
#include <memory>
#include <string>
#include <vector>

#include "core/petsc_handle.hpp"
#include "output/field_output.hpp"
#include "output/output_options.hpp"
#include "output/probe.hpp"
#include "output/probe_csv.hpp"
#include "time/stage.hpp"
#include "verification/analytic.hpp"

namespace poroheart {

// What the output reads; the solid parts are null without mechanics, ep without electrophysiology.
struct OutputSources {
  MPI_Comm comm = MPI_COMM_NULL;  // the ranks of the run
  const Mesh* mesh = nullptr;
  SolidProblem* problem = nullptr;
  const MechanicsStage* mechanics = nullptr;
  const ActivationStage* activation = nullptr;
  Monodomain* ep = nullptr;
  const AnalyticSolution* analytic = nullptr;
  TiedProblem* tying = nullptr;  // bodies tied on interfaces, if any
  ContactProblem* contact = nullptr;  // bodies in contact, if any
};

class OutputStage : public Stage {
 public:
  // resume_at >= 0: a restart at that time (probes.csv and the .pvd index are cut back to it and
  // continued). Collective; InputError if the output cannot be set up.
  OutputStage(const std::string& name, const OutputOptions& options, std::vector<std::shared_ptr<Probe>> probes,
              const OutputSources& sources, double resume_at);

  std::string name() const override { return "output"; }
  StageStep advance(double, double) override { return {}; }
  void accept(const AcceptedStep& step) override;
  void state(CheckpointState& c) override;
  void report(RunSummary& s) const override;

  const std::vector<int>& probe_widths() const { return widths_; }

 private:
  std::vector<double> probe_values(const AcceptedStep& step);
  ProbeInputs inputs(double t, double dt) const;
  OutputSources in_;
  std::vector<std::shared_ptr<Probe>> probes_;
  std::vector<int> widths_;
  std::vector<std::string> columns_;
  std::unique_ptr<ProbeCsv> csv_;            // rank 0
  std::unique_ptr<FieldOutput> fields_;
  bool needs_reactions_ = false;
  PetscHandle<Vec> R_raw_;                   // f_int - f_ext, for reaction probes
  int rank_ = 0;
  std::vector<double> last_values_;
  double error2_ = 0.0, reference2_ = 0.0;   // space–time integrals of the pressure error
  double output_s_ = 0.0, verification_s_ = 0.0;
};

}  // namespace poroheart
