#pragma once
// A time-dependent problem that the one-step-theta stepper (solve/theta_stepper.hpp) advances:
// PETSc TS's IFunction/IJacobian in the endpoint form. The stepper owns the time algebra (the
// previous state, the theta weights, the second-order history) and hands each step to the
// problem as a ThetaStep; the problem's residual R(U) at t_{n+1} then holds every time term:
//   first order (Darcy): the change of fluid content m(U) - m(U_n) and the theta-weighted fluxes
//     theta Q(U) + (1 - theta) Q(U_n) (the conservative form: m is a nonlinear function of U, so
//     the rate is not a linear combination of dof rates; darcy_element.hpp);
//   second order (inertia): M a with a = shift U + a_hist, and the Jacobian gains shift M;
//     a dashpot C v with v = v_shift U + v_hist, and the Jacobian gains v_shift C;
//   point history (viscous rates): (x - x_n) / dt, backward Euler (docs/architecture.md says why).
#include "core/petsc_error.hpp"
#include "io/checkpoint.hpp"
#include "solve/nonlinear_problem.hpp"

namespace poroheart {

struct ThetaStep {
  double t = 0.0;       // the step's end time t_{n+1}
  double dt = 0.0;
  double theta = 1.0;
  Vec U_n = nullptr;    // the last accepted state
  // Second order, the endpoint form of the acceleration: a = shift U + a_hist (else 0, null).
  double shift = 0.0;
  Vec a_hist = nullptr;
  // and of the velocity: v = v_shift U + v_hist.
  double v_shift = 0.0;
  Vec v_hist = nullptr;
};

class ImplicitProblem : public NonlinearProblem {
 public:
  // Whether the problem has inertia (M a in its residual): the stepper then keeps v and a.
  virtual bool second_order() const = 0;
  // The step the coming residuals and Jacobians belong to.
  virtual void begin_step(const ThetaStep& step) = 0;
  // Writes the prescribed values at time t into U.
  virtual void apply_dirichlet(Vec U, double t) const = 0;
  // The state the run starts from (before the prescribed values): zero, unless the problem's
  // unknowns start elsewhere (a 0D circulation's initial pressures).
  virtual void initial_state(Vec U) const { PH_PETSC(VecZeroEntries(U)); }
  // Second order: the acceleration in equilibrium with the loads at t, M A = -R_static(U, t),
  // A = 0 on prescribed and algebraic (pressure) dofs: a consistent start for the theta scheme.
  virtual void initial_acceleration(Vec U, double t, Vec A) = 0;
  // Where each owned row of the problem's vectors sits in the order that does not depend on the
  // partition (what checkpoints store, so that any number of ranks can restart them).
  virtual const NaturalOrder& natural_order() const = 0;
};

}  // namespace poroheart
