#include "output/output_stage.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "core/collectively.hpp"
#include "core/petsc_error.hpp"

namespace poroheart {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

bool tracked_by_electrophysiology(ProbeKind kind) {
  return kind == ProbeKind::ActivationTime || kind == ProbeKind::Potential;
}

}  // namespace

OutputStage::OutputStage(const std::string& name, const OutputOptions& options, std::vector<ProbeSpec> probes,
                         const OutputSources& sources, double resume_at)
    : in_(sources), specs_(std::move(probes)) {
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank_);
  std::error_code ec;
  if (rank_ == 0) std::filesystem::create_directories(options.directory, ec);
  MPI_Barrier(PETSC_COMM_WORLD);
  tracked_.assign(specs_.size(), -1);
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (in_.ep && (!in_.problem || tracked_by_electrophysiology(specs_[i].kind)))
      tracked_[i] = in_.ep->track_point(specs_[i].point);
  collectively([&] {  // probes and probes.csv live on rank 0, which sees the gathered solution
    if (rank_ != 0) return;
    if (in_.problem) {
      probes_ = std::make_unique<Probes>(*in_.mesh, *in_.problem, specs_);
      columns_ = probes_->columns();
      for (std::size_t i = 0; i < specs_.size(); ++i) widths_.push_back(probes_->width(i));
    } else {
      for (const auto& p : specs_) columns_.push_back(p.name);
      widths_.assign(specs_.size(), 1);
    }
    if (specs_.empty()) return;
    const auto file = options.directory / "probes.csv";
    csv_ = resume_at >= 0.0 ? std::make_unique<ProbeCsv>(file, columns_, resume_at) : std::make_unique<ProbeCsv>(file, columns_);
  });
  if (options.vtu) fields_ = std::make_unique<FieldOutput>(name, *in_.mesh, options, in_.problem, in_.ep, resume_at);
  if (!in_.problem || specs_.empty()) return;
  int needs = rank_ == 0 && probes_->needs_reactions();
  MPI_Bcast(&needs, 1, MPI_INT, 0, PETSC_COMM_WORLD);
  needs_reactions_ = needs;
  R_raw_.reset(in_.problem->create_vector());
  PH_PETSC(VecScatterCreateToZero(R_raw_, to_zero_.out(), full_.out()));
}

std::vector<double> OutputStage::on_rank_zero(Vec v) {
  PH_PETSC(VecScatterBegin(to_zero_, v, full_, INSERT_VALUES, SCATTER_FORWARD));
  PH_PETSC(VecScatterEnd(to_zero_, v, full_, INSERT_VALUES, SCATTER_FORWARD));
  if (rank_ != 0) return {};
  PetscInt n;
  const PetscScalar* a;
  PH_PETSC(VecGetSize(full_, &n));
  PH_PETSC(VecGetArrayRead(full_, &a));
  std::vector<double> out(a, a + n);
  PH_PETSC(VecRestoreArrayRead(full_, &a));
  return out;
}

// The probes' values, flattened in column order (rank 0; empty elsewhere). Collective: an error
// on rank 0 (a full disk) stops every rank.
std::vector<double> OutputStage::probe_values(const AcceptedStep& step) {
  std::vector<double> collective(specs_.size(), 0.0);  // what all ranks compute together
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (tracked_[i] >= 0) {
      collective[i] = specs_[i].kind == ProbeKind::ActivationTime ? in_.ep->point_activation_time(tracked_[i])
                                                                   : in_.ep->point_potential(tracked_[i]);
      continue;
    }
    const Vec U = in_.mechanics->displacement();
    switch (specs_[i].kind) {
      case ProbeKind::FluidMass:
        collective[i] = in_.problem->options().perfusion->density * in_.problem->fluid_volume(U);
        break;
      case ProbeKind::StrainEnergy: collective[i] = in_.problem->strain_energy(U, step.t); break;
      case ProbeKind::KineticEnergy: collective[i] = in_.problem->kinetic_energy(in_.mechanics->velocity()); break;
      case ProbeKind::FluidOutflow: collective[i] = in_.problem->prescribed_inflow(specs_[i].tag, step.t); break;
      case ProbeKind::ActiveTension:
        if (in_.activation) collective[i] = in_.activation->tension(specs_[i].tag);
        break;
      default: break;
    }
  }
  std::vector<double> full, raw;
  if (in_.problem) {

    const Vec U = in_.mechanics->displacement();
    full = on_rank_zero(U);
    if (needs_reactions_) {
      in_.problem->raw_residual(U, step.t, R_raw_);
      raw = on_rank_zero(R_raw_);
    }
  }
  std::vector<double> values;
  collectively([&] {
    if (rank_ != 0) return;
    values = in_.problem ? probes_->evaluate(full, raw, collective, step.dt) : collective;
    csv_->add(step.t, values);
  });
  return values;
}

void OutputStage::accept(const AcceptedStep& step) {
  if (in_.analytic && step.step > 0) {  // timed apart: the work-precision benchmarks report the run without it
    const auto t0 = Clock::now();
    double e2 = 0.0, r2 = 0.0;
    in_.problem->pressure_error(in_.mechanics->displacement(), step.t,
                                [&](const Vec3& X, double time) { return in_.analytic->pressure(X, time); }, e2, r2);
    error2_ += step.dt * e2;
    reference2_ += step.dt * r2;
    verification_s_ += seconds(t0);
  }
  const auto t0 = Clock::now();
  if (!specs_.empty()) {
    last_values_ = probe_values(step);
  }
  if (fields_ && step.write_fields) fields_->write(step.step, step.t, in_.mechanics ? in_.mechanics->displacement() : nullptr);
  output_s_ += seconds(t0);
}

void OutputStage::state(CheckpointState& c) {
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
