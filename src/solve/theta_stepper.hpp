#pragma once
// One-step-theta time stepping of an ImplicitProblem (solve/implicit_problem.hpp) with Newton:
// first order (the problem's time terms take U_n, dt and theta from the step) and second order.
//
// Second order (endpoint form, DESIGN.md): with u_n, v_n, a_n of the last step,
//   v = (u - u_n)/(theta dt) - (1-theta)/theta v_n,   a = (v - v_n)/(theta dt) - (1-theta)/theta a_n
//     = shift u + a_hist,  shift = 1/(theta dt)^2,
//   a_hist = -shift u_n - v_n/(theta^2 dt) - (1-theta)/theta a_n.
// It starts from rest (v_0 = 0) with a_0 in equilibrium with the loads at t = 0.
// Each step starts from a predictor (without inertia the last accepted increment extrapolated;
// with inertia and theta = 1 the step with the acceleration a_p extrapolated linearly in time from
// a_{n-1} and a_n: v = v_n + dt a_p in the formulas above gives u = u_n + dt v_n + dt^2 a_p, for
// equal steps 4 u_n - 6 u_{n-1} + 4 u_{n-2} - u_{n-3}, the cubic through the last four states),
// kept only if the predicted state is admissible. The acceleration term is for theta = 1 only: for
// theta < 1 an error in a comes back with the factor -(1-theta)/theta every step (undamped at
// theta = 1/2), and such a predictor can be far off, so there it is u_n + dt v_n.
// Newton's rtol stays relative to the residual of u_n under the step's loads, as without a
// predictor. Where Newton keeps a Jacobian J (modified Newton) that residual is not evaluated but
// linearised about the prediction u_p, R(u_n) = R(u_p) - J (u_p - u_n) to first order in the
// step: one product with J instead of one residual, for the scale of the tolerance.
#include "core/petsc_handle.hpp"
#include "io/checkpoint.hpp"
#include "solve/implicit_problem.hpp"
#include "solve/newton.hpp"

namespace poroheart {

class ThetaStepper {
 public:
  ThetaStepper(ImplicitProblem& problem, NewtonSolver& newton, double theta);

  // Solves the step from the committed state at t to t + dt; the trial state is kept until
  // commit() accepts or restore() drops it.
  NewtonResult step(double t, double dt);
  void commit();
  void restore();
  // The stepper's state in a checkpoint: U, and the predictor's or the second order's history.
  void state(CheckpointState& c);

  Vec solution() const { return U_; }  // the trial state after step, the committed one after commit
  Vec velocity() const { return V_; }  // second order only (else null)

 private:
  ImplicitProblem& problem_;
  NewtonSolver& newton_;
  double theta_;
  PetscHandle<Vec> U_, U_n_, R_;
  PetscHandle<Vec> U_older_;  // u_{n-1}, for the first-order predictor
  PetscHandle<Vec> dU_, JdU_;   // the prediction's increment and its product with the kept Jacobian
  double dt_last_ = 0.0;
  bool predict(double t_next, double dt, double& reference);
  PetscHandle<Vec> V_, A_, V_n_, A_n_, A_hist_, V_hist_;  // second order
  PetscHandle<Vec> A_older_;  // a_{n-1}, for the predictor
  double dt_a_ = 0.0;         // t_n - t_{n-1}, between a_{n-1} and a_n (0: no a_{n-1} yet)
  double shift_ = 0.0;
};

}  // namespace poroheart
