#include "time/mechanics_stage.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/petsc_error.hpp"

namespace poroheart {
namespace {

bool all_finite(Vec v) {
  PetscReal norm;
  VecNorm(v, NORM_INFINITY, &norm);
  return std::isfinite(norm);
}

}  // namespace

MechanicsStage::MechanicsStage(SolidProblem& problem, NewtonSolver& newton, double theta)
    : problem_(problem),
      newton_(newton),
      theta_(theta),
      U_(problem.create_vector()),
      U_n_(problem.create_vector()),
      R_(problem.create_vector()) {
  PH_PETSC(VecZeroEntries(U_));
  if (!problem.options().inertia) {
    U_older_.reset(problem.create_vector());
    return;
  }
  for (PetscHandle<Vec>* v : {&V_, &A_, &V_n_, &A_n_, &A_hist_}) {
    v->reset(problem.create_vector());
    PH_PETSC(VecZeroEntries(*v));
  }
  problem.apply_dirichlet(U_, 0.0);
  problem.initial_acceleration(U_, 0.0, A_);
  PH_PETSC(VecCopy(A_, A_n_));
}

std::string MechanicsStage::name() const {
  const std::string solid = problem_.options().inertia ? "solid_dynamic_theta" : "solid_quasi_static";
  return problem_.options().perfusion ? solid + "+darcy_theta" : solid;  // one monolithic solve
}

StageStep MechanicsStage::advance(double t, double dt) {
  PH_PETSC(VecCopy(U_, U_n_));
  problem_.set_previous_state(U_n_);
  problem_.set_time_step(dt, theta_);
  // Quasi-static predictor: extrapolate the last accepted increment (saves about one Newton
  // iteration per step); kept only if the extrapolated state is admissible.
  if (U_older_ && dt_last_ > 0.0) {
    PH_PETSC(VecAXPBYPCZ(U_, dt / dt_last_, -dt / dt_last_, 1.0, U_n_, U_older_));
    problem_.apply_dirichlet(U_, t + dt);
    if (!problem_.residual(U_, t + dt, R_)) PH_PETSC(VecCopy(U_n_, U_));
  }
  problem_.apply_dirichlet(U_, t + dt);
  double shift = 0.0;
  if (A_hist_) {
    shift = 1.0 / (theta_ * dt * theta_ * dt);
    PH_PETSC(VecAXPBYPCZ(A_hist_, -shift, -1.0 / (theta_ * theta_ * dt), 0.0, U_n_, V_n_));
    PH_PETSC(VecAXPY(A_hist_, -(1.0 - theta_) / theta_, A_n_));
    problem_.set_inertia(shift, A_hist_);
  }
  const NewtonResult res = newton_.solve(U_, t + dt);
  StageStep out;
  out.iterations = res.iterations;
  out.linear_iterations = res.linear_iterations;
  out.abandoned = res.abandoned;
  if (res.abandoned) return out;
  if (!res.converged || !all_finite(U_)) {
    out.converged = false;
    out.reason = res.reason;
    std::ostringstream msg;
    msg << "; Newton residuals:";
    for (double r : res.residual_history) msg << " " << r;
    if (problem_.porosity_failed()) msg << "; the porosity law has no solution in (0, 1) at some point";
    if (problem_.worst_jacobian() <= problem_.options().min_jacobian)
      msg << "; cell " << problem_.worst_cell() << " has det F = " << problem_.worst_jacobian();
    out.failure = msg.str();
    return out;
  }
  if (A_hist_) {  // the step's velocity and acceleration
    PH_PETSC(VecCopy(V_n_, V_));
    PH_PETSC(VecAXPBYPCZ(V_, 1.0 / (theta_ * dt), -1.0 / (theta_ * dt), -(1.0 - theta_) / theta_, U_, U_n_));
    PH_PETSC(VecWAXPY(A_, shift, U_, A_hist_));
  }
  dt_last_ = dt;
  char detail[64];
  std::snprintf(detail, sizeof detail, "newton %d  |R| = %.3e", res.iterations,
                res.residual_history.empty() ? 0.0 : res.residual_history.back());
  out.detail = detail;
  return out;
}

void MechanicsStage::commit() {
  problem_.commit_history();
  if (U_older_) PH_PETSC(VecCopy(U_n_, U_older_));
  if (A_hist_) {
    PH_PETSC(VecCopy(V_, V_n_));
    PH_PETSC(VecCopy(A_, A_n_));
  }
}

void MechanicsStage::restore() {
  PH_PETSC(VecCopy(U_n_, U_));
  if (A_hist_) {
    PH_PETSC(VecCopy(V_n_, V_));
    PH_PETSC(VecCopy(A_n_, A_));
  }
}

// A stop checkpoint also keeps modified Newton's Jacobian, so that the continued run takes the
// iterations the uninterrupted one takes; after a periodic one, both assemble a fresh Jacobian.
void MechanicsStage::state(CheckpointState& c) {
  c.entry("U", U_);
  c.entry("dt_last", dt_last_);
  if (U_older_) c.entry("U_older", U_older_);
  if (A_hist_) {
    c.entry("V", V_n_);
    c.entry("A", A_n_);
  }
  std::vector<double> history = problem_.history();
  c.entry("solid_history", history);
  if (c.reading()) {
    problem_.restore_history(history);
    if (A_hist_) {
      PH_PETSC(VecCopy(V_n_, V_));
      PH_PETSC(VecCopy(A_n_, A_));
    }
    newton_.read_kept_jacobian(c.file());
  } else if (c.at_stop()) {
    newton_.write_kept_jacobian(c.file());
  } else {
    newton_.forget_jacobian();
  }
}

void MechanicsStage::report(RunSummary& s) const {
  const AssemblyTimings& a = problem_.timings();
  s.assembly_s = a.residual_s + a.jacobian_s;
  s.residual_assembly_s = a.residual_s;
  s.jacobian_assembly_s = a.jacobian_s;
  s.residual_assemblies = a.residuals;
  s.jacobian_assemblies = a.jacobians;
  s.solve_s = newton_.linear_solve_seconds();
}

}  // namespace poroheart
