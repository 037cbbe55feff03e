#pragma once
// Newton's method on a NonlinearProblem (solve/nonlinear_problem.hpp) through PETSc SNES (line
// search, tolerances, and any -snes_/-ksp_/-pc_ option passed through), with the linear solver
// chosen in the config.
#include <petscsnes.h>

#include <string>
#include <vector>

#include "core/petsc_handle.hpp"
#include "io/checkpoint.hpp"
#include "solve/nonlinear_problem.hpp"

namespace poroheart {

struct NewtonOptions {
  double rtol = 1e-9;         // ||R|| / ||R_0||
  double atol = 1e-10;        // ||R||
  double stol = 1e-12;        // ||dU|| / ||U||
  int max_iterations = 25;
  std::string line_search = "basic";  // bt | basic | l2 | cp
  // Jacobian reuse (modified Newton): keep the last Jacobian and its factorisation / preconditioner,
  // across iterations and steps, while each Newton step still reduces ||R|| by this factor or more;
  // a slower step assembles a fresh one. The residual stays exact, so the converged state meets the
  // same tolerances. 0: a fresh Jacobian every iteration (Newton proper). Config key
  // solver.newton.jacobian_reuse.
  double jacobian_reuse = 0.0;
  // Whether a time step starts from the stepper's predictor (solve/theta_stepper.hpp) or from the
  // last state. Config key solver.newton.predictor.
  bool predictor = true;
  // How long a Newton solve may still run after a stop signal before it is abandoned (s; config
  // checkpoint.stop_grace): the run then stops at the last committed step.
  double stop_grace = 2.0;
};

struct LinearSolverOptions {
  std::string type = "direct";     // direct (MUMPS LU) | gamg | hypre | fieldsplit
  double rtol = 1e-8;              // iterative solvers
  std::string petsc_options;       // passed to PETSc's options database as given
  // With type direct: keep the LU factorisation of an earlier Jacobian as the preconditioner of
  // GMRES on the current Jacobian (Newton-Krylov, Knoll & Keyes 2004 sec. 3.1, "lagging" the
  // preconditioner), and factorise anew only after a linear solve that took more than this many
  // Krylov iterations or failed. With the assembled operator the Jacobian is still assembled every
  // iteration (matrix_free: below), so Newton's convergence stays that of Newton proper to the
  // Krylov tolerance rtol. 0: factorise every Jacobian (preonly). Config key
  // solver.linear.refactor_after.
  int refactor_after = 0;
  // With type direct: "lu", or "ldlt", MUMPS's symmetric indefinite LDL^T (sym = 2) of the upper
  // triangle, about half LU's flops and memory. Alone (preonly) it needs a symmetric Jacobian:
  // each one to be factorised is checked, and one that is not symmetric is factorised by LU from
  // then on. With refactor_after it preconditions GMRES on the whole Jacobian, so a Jacobian that
  // is only nearly symmetric (a follower load) still gives Newton's steps. Config key
  // solver.linear.factorization.
  std::string factorization = "lu";
  // With type direct and refactor_after: GMRES works on the Jacobian's action by a difference of
  // residuals, J v = (R(U + h v) - R(U)) / h (PETSc's MatMFFD; Jacobian-free Newton-Krylov, Knoll
  // & Keyes 2004 sec. 2.2 and 3.1), one residual per Krylov iteration, and the assembled Jacobian
  // is only its preconditioner's: kept with its factorisation until a linear solve takes more than
  // refactor_after Krylov iterations or fails (or, with jacobian_reuse, a Newton step reduces ||R||
  // by less than that factor), then assembled and factorised anew. Config key
  // solver.linear.operator: matrix_free (default assembled).
  bool matrix_free = false;
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;
  int linear_iterations = 0;
  std::vector<double> residual_history;
  std::string reason;
  // Abandoned because a stop signal (core/stop_signal.hpp) is older than the grace time: the
  // step was not finished and is to be undone, not cut.
  bool abandoned = false;
};

class NewtonSolver {
 public:
  NewtonSolver(NonlinearProblem& problem, NewtonOptions newton, LinearSolverOptions linear);
  NewtonSolver(const NewtonSolver&) = delete;
  NewtonSolver& operator=(const NewtonSolver&) = delete;

  // Solves R(U, t) = 0; U holds the initial guess (with Dirichlet values set) and the result.
  // rtol is relative to `reference` where it is > 0 (a predictor's caller: the norm of the
  // residual before the prediction), else to ||R|| at the initial guess; `initial`, if given,
  // is R at the initial guess, already evaluated.
  NewtonResult solve(Vec U, double t, double reference = 0.0, Vec initial = nullptr);
  bool predictor() const { return predictor_; }
  // Whether the next iteration will use the kept Jacobian (modified Newton), and y = J x with it.
  bool keeps_jacobian() const { return keep_jacobian(); }
  void multiply_kept_jacobian(Vec x, Vec y) const;
  double linear_solve_seconds() const { return linear_s_; }
  long long factorisations() const { return factorisations_; }  // LU or preconditioner set-ups
  // "lu" or "ldlt": the factorisation in use; why LDL^T gave way to LU, if it did.
  const std::string& factorization() const { return factorization_; }
  const std::string& factorization_note() const { return factorization_note_; }
  double jacobian_megabytes() const;  // this rank's part of the Jacobian: its values, columns, rows
  // The next iteration assembles a fresh Jacobian (after a checkpoint: a restarted run, which
  // starts without a kept Jacobian, then takes exactly the same iterations).
  void forget_jacobian() {
    jacobian_valid_ = false;
    factor_stale_ = true;
  }
  // The kept Jacobian (modified Newton) in a checkpoint, so that a run restarted from it takes the
  // same iterations as the uninterrupted run (used where a run stops early: a stop checkpoint).
  // Nothing is written when no Jacobian is kept; a checkpoint without one is read as such.
  void write_kept_jacobian(CheckpointFile& f) const;
  void read_kept_jacobian(CheckpointFile& f);

 private:
  NonlinearProblem& problem_;
  PetscHandle<SNES> snes_;
  PetscHandle<Vec> residual_;
  PetscHandle<Mat> jacobian_;
  double t_ = 0.0;
  double rtol_ = 0.0, reference_ = 0.0;
  bool predictor_ = true;
  double linear_s_ = 0.0;
  std::vector<double> history_;
  // Jacobian reuse: whether the matrix held in jacobian_ may serve the next iteration, and the
  // problem's Jacobian parameter it was assembled with (the inertia shift: a new dt changes it).
  double reuse_ratio_ = 0.0;
  bool jacobian_valid_ = false;
  double jacobian_parameter_ = 0.0;
  bool keep_jacobian() const;
  // solver.linear.refactor_after, and whether the kept factorisation must go (a failed solve).
  int refactor_after_ = 0;
  bool matrix_free_ = false;
  bool factor_stale_ = true;
  long long factorisations_ = 0;
  void choose_factorisation(SNES snes, Mat P);
  std::string factorization_ = "lu", factorization_note_;
  void check_symmetric(Mat P);
  // The state of the last residual evaluation and whether it was admissible (saves evaluating
  // the converged state once more).
  PetscHandle<Vec> last_state_;
  bool last_admissible_ = false;
  PetscHandle<Vec> start_;  // the initial guess, for a retry
  NewtonResult solve_once(Vec U, double t, Vec initial);
  static PetscErrorCode form_residual(SNES, Vec x, Vec f, void* ctx);
  static PetscErrorCode form_jacobian(SNES, Vec x, Mat J, Mat P, void* ctx);
  static PetscErrorCode monitor(SNES, PetscInt it, PetscReal norm, void* ctx);
  static PetscErrorCode converged(SNES, PetscInt it, PetscReal xnorm, PetscReal snorm, PetscReal fnorm,
                                  SNESConvergedReason* reason, void* ctx);
  double stop_grace_ = 2.0;
  bool abandoned_ = false;
  std::string cycling_;  // why the last solve's iterates cycled, empty if they did not
  void configure_linear_solver(const LinearSolverOptions& linear);
};

}  // namespace poroheart
