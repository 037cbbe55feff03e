#include "output/output_stage.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include "core/collectively.hpp"
#include "core/petsc_error.hpp"
#include "output/solid_fields.hpp"

namespace poroheart {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

}  // namespace

OutputStage::OutputStage(const std::string& name, const OutputOptions& options,
                         std::vector<std::shared_ptr<Probe>> probes, const OutputSources& sources, double resume_at)
    : in_(sources), probes_(std::move(probes)) {
  MPI_Comm_rank(in_.comm, &rank_);
  std::error_code ec;
  if (rank_ == 0) std::filesystem::create_directories(options.directory, ec);
  MPI_Barrier(in_.comm);
  const ProbeInputs at_start = inputs(0.0, 0.0);
  const char* comp[] = {"x", "y", "z"};
  for (const auto& p : probes_) {
    p->bind(at_start);
    const int w = p->width(in_.mesh->dim);
    widths_.push_back(w);
    for (int k = 0; k < w; ++k) columns_.push_back(w == 1 ? p->name() : p->name() + "." + comp[k]);
    needs_reactions_ = needs_reactions_ || p->needs_reactions();
  }
  collectively(in_.comm, [&] {  // probes.csv lives on rank 0
    if (rank_ != 0 || probes_.empty()) return;
    const auto file = options.directory / "probes.csv";
    csv_ = resume_at >= 0.0 ? std::make_unique<ProbeCsv>(file, columns_, resume_at) : std::make_unique<ProbeCsv>(file, columns_);
  });
  if (options.vtu) fields_ = std::make_unique<FieldOutput>(name, *in_.mesh, options, in_.problem, in_.ep, resume_at, in_.tying,
                                                         in_.contact);
  if (in_.problem && needs_reactions_) R_raw_.reset(in_.problem->create_vector());
}

ProbeInputs OutputStage::inputs(double t, double dt) const {
  ProbeInputs in{in_.comm, *in_.mesh};
  in.problem = in_.problem;
  in.mechanics = in_.mechanics;
  in.activation = in_.activation;
  in.ep = in_.ep;
  in.t = t;
  in.dt = dt;
  return in;
}

// The probes' values, flattened in column order. Each rank evaluates its part and the probes
// reduce; nothing is gathered. Collective: an error on rank 0 (a full disk) stops every rank.
std::vector<double> OutputStage::probe_values(const AcceptedStep& step) {
  ProbeInputs in = inputs(step.t, step.dt);
  const PetscScalar* r = nullptr;
  std::optional<SolidProblem::LocalValues> u;
  if (in_.problem) {
    const Vec U = in_.mechanics->displacement();
    if (needs_reactions_) {  // before the local values: the assembly reads U's ghosts itself
      in_.problem->raw_residual(U, step.t, R_raw_);
      PH_PETSC(VecGetArrayRead(R_raw_, &r));
      in.r = r;
    }
    u.emplace(*in_.problem, U);
    in.u = &*u;
  }
  std::vector<double> values;
  for (const auto& p : probes_) {
    const std::vector<double> v = p->evaluate(in);
    values.insert(values.end(), v.begin(), v.end());
  }
  if (r) PH_PETSC(VecRestoreArrayRead(R_raw_, &r));
  collectively(in_.comm, [&] {
    if (rank_ == 0) csv_->add(step.t, values);
  });
  return values;
}

void OutputStage::accept(const AcceptedStep& step) {
  if (in_.analytic && step.step > 0) {  // timed apart: the work-precision benchmarks report the run without it
    const auto t0 = Clock::now();
    double e2 = 0.0, r2 = 0.0;
    pressure_error(*in_.problem, in_.mechanics->displacement(), step.t,
                                [&](const Vec3& X, double time) { return in_.analytic->pressure(X, time); }, e2, r2);
    error2_ += step.dt * e2;
    reference2_ += step.dt * r2;
    verification_s_ += seconds(t0);
  }
  const auto t0 = Clock::now();
  if (!probes_.empty()) last_values_ = probe_values(step);
  if (fields_ && step.write_fields) fields_->write(step.step, step.t, in_.mechanics ? in_.mechanics->displacement() : nullptr);
  output_s_ += seconds(t0);
}

// The last probe values go into the checkpoint too: a run restarted from a checkpoint at its
// end time takes no step, and its summary still reports them.
void OutputStage::state(CheckpointState& c) {
  if (c.reading()) last_values_.assign(columns_.size(), 0.0);
  if (last_values_.size() == columns_.size())
    for (std::size_t i = 0; i < columns_.size(); ++i) c.entry("probe_" + columns_[i], last_values_[i]);
  if (!in_.analytic) return;
  c.entry("error2", error2_);
  c.entry("reference2", reference2_);
}

void OutputStage::report(RunSummary& s) const {
  s.output_s = output_s_;
  s.verification_s = verification_s_;
  s.probe_columns = columns_;
  s.probe_values = last_values_;
  if (in_.analytic && reference2_ > 0.0) s.errors["pressure_l2_relative"] = std::sqrt(error2_ / reference2_);
}

}  // namespace poroheart
