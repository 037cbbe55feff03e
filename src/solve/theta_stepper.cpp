#include "solve/theta_stepper.hpp"

#include <cmath>

#include "core/petsc_error.hpp"

namespace poroheart {
namespace {

bool all_finite(Vec v) {
  PetscReal norm;
  PH_PETSC(VecNorm(v, NORM_INFINITY, &norm));
  return std::isfinite(norm);
}

}  // namespace

ThetaStepper::ThetaStepper(ImplicitProblem& problem, NewtonSolver& newton, double theta)
    : problem_(problem),
      newton_(newton),
      theta_(theta),
      U_(problem.create_vector()),
      U_n_(problem.create_vector()),
      R_(problem.create_vector()),
      dU_(problem.create_vector()),
      JdU_(problem.create_vector()) {
  problem.initial_state(U_);
  if (!problem.second_order()) {
    U_older_.reset(problem.create_vector());
    return;
  }
  for (PetscHandle<Vec>* v : {&V_, &A_, &V_n_, &A_n_, &A_older_, &A_hist_, &V_hist_}) {
    v->reset(problem.create_vector());
    PH_PETSC(VecZeroEntries(*v));
  }
  problem.apply_dirichlet(U_, 0.0);
  problem.initial_acceleration(U_, 0.0, A_);
  PH_PETSC(VecCopy(A_, A_n_));
}

NewtonResult ThetaStepper::step(double t, double dt) {
  PH_PETSC(VecCopy(U_, U_n_));
  ThetaStep s{.t = t + dt, .dt = dt, .theta = theta_, .U_n = U_n_};
  if (A_hist_) {
    shift_ = 1.0 / (theta_ * dt * theta_ * dt);
    PH_PETSC(VecAXPBYPCZ(A_hist_, -shift_, -1.0 / (theta_ * theta_ * dt), 0.0, U_n_, V_n_));
    PH_PETSC(VecAXPY(A_hist_, -(1.0 - theta_) / theta_, A_n_));
    s.shift = shift_;
    s.a_hist = A_hist_;
    // v = (U - U_n) / (theta dt) - (1 - theta) / theta v_n, as the step's velocity below.
    PH_PETSC(VecAXPBYPCZ(V_hist_, -1.0 / (theta_ * dt), -(1.0 - theta_) / theta_, 0.0, U_n_, V_n_));
    s.v_shift = 1.0 / (theta_ * dt);
    s.v_hist = V_hist_;
  }
  problem_.begin_step(s);
  problem_.apply_dirichlet(U_, t + dt);
  double reference = 0.0;
  const bool predicted = newton_.predictor() && dt_last_ > 0.0 && predict(t + dt, dt, reference);
  NewtonResult res = newton_.solve(U_, t + dt, reference, predicted ? R_.get() : nullptr);
  if (res.abandoned || !res.converged) return res;
  if (!all_finite(U_)) {
    res.converged = false;
    res.reason = "the solution has a non-finite entry";
    return res;
  }
  if (A_hist_) {  // the step's velocity and acceleration
    PH_PETSC(VecCopy(V_n_, V_));
    PH_PETSC(VecAXPBYPCZ(V_, 1.0 / (theta_ * dt), -1.0 / (theta_ * dt), -(1.0 - theta_) / theta_, U_, U_n_));
    PH_PETSC(VecWAXPY(A_, shift_, U_, A_hist_));
  }
  dt_last_ = dt;
  return res;
}

// From U_ = U_n (with the Dirichlet values at t_next): the last increment extrapolated (first
// order) or, second order, the step with the acceleration extrapolated linearly from the last two
// (theta = 1; a_n alone until there are two; else u_n + dt v_n),
// kept if admissible, with its residual in R_.
// `reference`: ||R|| at U_n, what Newton's rtol stays relative to, so that the predictor saves
// iterations and leaves the tolerance as it was without it; with a kept Jacobian J, its
// linearisation ||R(U_p) - J (U_p - U_n)|| about the prediction U_p. A prediction equal to U_n
// (a body at rest) keeps the residual already evaluated there.
bool ThetaStepper::predict(double t_next, double dt, double& reference) {
  const bool linearised = newton_.keeps_jacobian();
  PH_PETSC(VecCopy(U_, dU_));
  if (!linearised) {
    if (!problem_.residual(U_, t_next, R_)) return false;
    PH_PETSC(VecNorm(R_, NORM_2, &reference));
  }
  if (U_older_) {
    PH_PETSC(VecAXPBYPCZ(U_, dt / dt_last_, -dt / dt_last_, 1.0, U_n_, U_older_));
  } else {
    PH_PETSC(VecWAXPY(U_, dt, V_n_, U_n_));
    if (theta_ == 1.0) {  // u_n + dt v_n + dt^2 a_p, a_p = a_n + dt (a_n - a_{n-1}) / (t_n - t_{n-1})
      PH_PETSC(VecAXPY(U_, dt * dt, A_n_));
      if (dt_a_ > 0.0) PH_PETSC(VecAXPBYPCZ(U_, dt * dt * dt / dt_a_, -dt * dt * dt / dt_a_, 1.0, A_n_, A_older_));
    }
  }
  problem_.apply_dirichlet(U_, t_next);
  PH_PETSC(VecAYPX(dU_, -1.0, U_));  // U_p - U_n
  PetscReal change = 0.0;
  PH_PETSC(VecNorm(dU_, NORM_INFINITY, &change));
  if (change == 0.0 && !linearised) return true;  // at rest: R_ is already the prediction's residual
  if (!problem_.residual(U_, t_next, R_)) {
    PH_PETSC(VecCopy(U_n_, U_));
    problem_.apply_dirichlet(U_, t_next);
    return false;
  }
  if (linearised) {
    newton_.multiply_kept_jacobian(dU_, JdU_);
    PH_PETSC(VecAYPX(JdU_, -1.0, R_));
    PH_PETSC(VecNorm(JdU_, NORM_2, &reference));
  }
  return true;
}

void ThetaStepper::commit() {
  if (U_older_) PH_PETSC(VecCopy(U_n_, U_older_));
  if (A_hist_) {
    PH_PETSC(VecCopy(A_n_, A_older_));
    dt_a_ = dt_last_;
    PH_PETSC(VecCopy(V_, V_n_));
    PH_PETSC(VecCopy(A_, A_n_));
  }
}

void ThetaStepper::restore() {
  PH_PETSC(VecCopy(U_n_, U_));
  if (A_hist_) {
    PH_PETSC(VecCopy(V_n_, V_));
    PH_PETSC(VecCopy(A_n_, A_));
  }
}

void ThetaStepper::state(CheckpointState& c) {
  const NaturalOrder& order = problem_.natural_order();
  c.entry("U", U_, order);
  c.entry("dt_last", dt_last_);
  if (U_older_) c.entry("U_older", U_older_, order);
  if (A_hist_) {
    c.entry("V", V_n_, order);
    c.entry("A", A_n_, order);
    c.entry("A_older", A_older_, order);
    c.entry("dt_a", dt_a_);
  }
  if (c.reading() && A_hist_) {
    PH_PETSC(VecCopy(V_n_, V_));
    PH_PETSC(VecCopy(A_n_, A_));
  }
}

}  // namespace poroheart
