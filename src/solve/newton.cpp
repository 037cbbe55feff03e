#include "solve/newton.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/petsc_error.hpp"
#include "core/stop_signal.hpp"

namespace poroheart {
namespace {

// Sets a PETSc option unless the options database has it already (from the config or the command line).
void set_default_option(const char* name, const char* value) {
  PetscBool set = PETSC_FALSE;
  PH_PETSC(PetscOptionsHasName(nullptr, nullptr, name, &set));
  if (!set) PH_PETSC(PetscOptionsSetValue(nullptr, name, value));
}

}  // namespace

NewtonSolver::NewtonSolver(NonlinearProblem& problem, NewtonOptions newton, LinearSolverOptions linear)
    : problem_(problem) {
  residual_.reset(problem.create_vector());
  last_state_.reset(problem.create_vector());
  start_.reset(problem.create_vector());
  jacobian_.reset(problem.create_matrix());
  PH_PETSC(SNESCreate(problem_.comm(), snes_.out()));
  PH_PETSC(SNESSetType(snes_, SNESNEWTONLS));
  PH_PETSC(SNESSetFunction(snes_, residual_, form_residual, this));
  PH_PETSC(SNESSetJacobian(snes_, jacobian_, jacobian_, form_jacobian, this));
  PH_PETSC(SNESSetTolerances(snes_, newton.atol, newton.rtol, newton.stol, newton.max_iterations, 100000));
  PH_PETSC(SNESMonitorSet(snes_, monitor, this, nullptr));
  PH_PETSC(SNESSetConvergenceTest(snes_, converged, this, nullptr));
  SNESLineSearch ls;
  PH_PETSC(SNESGetLineSearch(snes_, &ls));
  PH_PETSC(SNESLineSearchSetType(ls, newton.line_search.c_str()));
  if (!linear.petsc_options.empty()) PH_PETSC(PetscOptionsInsertString(nullptr, linear.petsc_options.c_str()));
  rtol_ = newton.rtol;
  predictor_ = newton.predictor;
  reuse_ratio_ = newton.jacobian_reuse;
  stop_grace_ = newton.stop_grace;
  configure_linear_solver(linear);
  PH_PETSC(SNESSetFromOptions(snes_));
}

void NewtonSolver::configure_linear_solver(const LinearSolverOptions& linear) {
  KSP ksp;
  PC pc;
  PH_PETSC(SNESGetKSP(snes_, &ksp));
  PH_PETSC(KSPGetPC(ksp, &pc));
  if (linear.type == "direct") {
    refactor_after_ = linear.refactor_after;
    matrix_free_ = linear.matrix_free && refactor_after_ > 0;
    // The Krylov operator a difference of residuals, the assembled Jacobian the preconditioner's.
    if (matrix_free_) PH_PETSC(SNESSetUseMatrixFree(snes_, PETSC_TRUE, PETSC_FALSE));
    if (refactor_after_ > 0) {
      // GMRES preconditioned by a kept LU; past 3x the refactoring threshold the direction found
      // so far is taken (the line search judges it) and the next Jacobian is factorised.
      PH_PETSC(KSPSetType(ksp, KSPGMRES));
      PH_PETSC(KSPSetTolerances(ksp, linear.rtol, PETSC_DEFAULT, PETSC_DEFAULT, 3 * refactor_after_));
      PH_PETSC(SNESSetMaxLinearSolveFailures(snes_, 1000000));
    } else {
      PH_PETSC(KSPSetType(ksp, KSPPREONLY));
    }
    factorization_ = linear.factorization;
    PH_PETSC(PCSetType(pc, factorization_ == "ldlt" ? PCCHOLESKY : PCLU));
    PH_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  } else if (linear.type == "gamg" || linear.type == "hypre") {
    PH_PETSC(KSPSetType(ksp, KSPGMRES));
    PH_PETSC(KSPSetTolerances(ksp, linear.rtol, PETSC_DEFAULT, PETSC_DEFAULT, 2000));
    if (linear.type == "hypre") {
      PH_PETSC(PCSetType(pc, PCHYPRE));
    } else {
      PH_PETSC(PCSetType(pc, PCGAMG));
      MatNullSpace nsp = problem_.near_null_space();
      PH_PETSC(MatSetNearNullSpace(jacobian_, nsp));
      PH_PETSC(MatNullSpaceDestroy(&nsp));
    }
  } else if (linear.type == "fieldsplit") {
    // Schur complement on the pressure: A00 by AMG, S by the "selfp" approximation.
    PH_PETSC(KSPSetType(ksp, KSPFGMRES));
    PH_PETSC(KSPSetTolerances(ksp, linear.rtol, PETSC_DEFAULT, PETSC_DEFAULT, 2000));
    PH_PETSC(PCSetType(pc, PCFIELDSPLIT));
    const std::vector<FieldRows> fields = problem_.fields();
    const std::vector<PetscInt>& u_rows = fields.at(0).rows;
    std::vector<PetscInt> p_rows;
    for (std::size_t f = 1; f < fields.size(); ++f) p_rows.insert(p_rows.end(), fields[f].rows.begin(), fields[f].rows.end());
    IS is_u, is_p;
    PH_PETSC(ISCreateGeneral(problem_.comm(), static_cast<PetscInt>(u_rows.size()), u_rows.data(), PETSC_COPY_VALUES, &is_u));
    PH_PETSC(ISCreateGeneral(problem_.comm(), static_cast<PetscInt>(p_rows.size()), p_rows.data(), PETSC_COPY_VALUES, &is_p));
    // GAMG on the displacement block needs the rigid-body modes (composed on its index set).
    MatNullSpace nsp = problem_.near_null_space();
    PH_PETSC(PetscObjectCompose(reinterpret_cast<PetscObject>(is_u), "nearnullspace", reinterpret_cast<PetscObject>(nsp)));
    PH_PETSC(MatNullSpaceDestroy(&nsp));
    PH_PETSC(PCFieldSplitSetIS(pc, "u", is_u));
    PH_PETSC(PCFieldSplitSetIS(pc, "p", is_p));
    PH_PETSC(PCFieldSplitSetType(pc, PC_COMPOSITE_SCHUR));
    PH_PETSC(PCFieldSplitSetSchurFactType(pc, PC_FIELDSPLIT_SCHUR_FACT_FULL));
    PH_PETSC(PCFieldSplitSetSchurPre(pc, PC_FIELDSPLIT_SCHUR_PRE_SELFP, nullptr));
    // Defaults of the blocks; solver.linear.petsc_options may set any of them otherwise.
    set_default_option("-fieldsplit_u_pc_type", "gamg");
    set_default_option("-fieldsplit_u_ksp_type", "preonly");
    set_default_option("-fieldsplit_p_pc_type", "jacobi");
    set_default_option("-fieldsplit_p_ksp_type", "preonly");
    PH_PETSC(ISDestroy(&is_u));
    PH_PETSC(ISDestroy(&is_p));
  }
  PH_PETSC(KSPSetFromOptions(ksp));
}

PetscErrorCode NewtonSolver::form_residual(SNES snes, Vec x, Vec f, void* ctx) {
  auto* self = static_cast<NewtonSolver*>(ctx);
  try {
    self->last_admissible_ = self->problem_.residual(x, self->t_, f);
    PetscCall(VecCopy(x, self->last_state_));
    if (!self->last_admissible_) PetscCall(SNESSetFunctionDomainError(snes));
  } catch (const std::exception&) {
    return PETSC_ERR_LIB;  // C++ exceptions must not cross PETSc's C frames
  }
  return 0;
}

PetscErrorCode NewtonSolver::form_jacobian(SNES snes, Vec x, Mat A, Mat P, void* ctx) {
  auto* self = static_cast<NewtonSolver*>(ctx);
  if (self->matrix_free_) {
    // The matrix-free operator's base point becomes x; a slow last linear solve retires P.
    PetscCall(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
    KSP ksp;
    PetscInt its = 0;
    KSPConvergedReason reason;
    PetscCall(SNESGetKSP(snes, &ksp));
    PetscCall(KSPGetIterationNumber(ksp, &its));
    PetscCall(KSPGetConvergedReason(ksp, &reason));
    if (reason < 0 || its > self->refactor_after_) self->jacobian_valid_ = false;
  }
  if (self->keep_jacobian()) return 0;  // P untouched: the PC keeps its factorisation too
  try {
    self->problem_.jacobian(x, self->t_, P);
    self->jacobian_valid_ = true;
    self->jacobian_parameter_ = self->problem_.jacobian_parameter();
    self->choose_factorisation(snes, P);
  } catch (const std::exception&) {
    return PETSC_ERR_LIB;
  }
  return 0;
}

// With refactor_after: the PC keeps its factorisation (of an earlier Jacobian) while the last
// linear solve converged within refactor_after Krylov iterations. LDL^T alone first checks that
// the Jacobian it factorises is symmetric.
void NewtonSolver::choose_factorisation(SNES snes, Mat P) {
  KSP ksp;
  PH_PETSC(SNESGetKSP(snes, &ksp));
  bool keep = false;
  if (refactor_after_ > 0 && !factor_stale_ && !matrix_free_) {  // matrix-free: P is new only to be factorised
    PetscInt its = 0;
    KSPConvergedReason reason;
    PH_PETSC(KSPGetIterationNumber(ksp, &its));
    PH_PETSC(KSPGetConvergedReason(ksp, &reason));
    keep = reason > 0 && its <= refactor_after_;
  }
  // SNES decides on reuse after this callback, from its preconditioner lag: -2 rebuilds once, -1 keeps.
  PH_PETSC(SNESSetLagPreconditioner(snes, keep ? -1 : -2));
  factor_stale_ = false;
  if (keep) return;
  ++factorisations_;
  if (factorization_ == "ldlt" && refactor_after_ == 0) check_symmetric(P);
}

// LDL^T alone factorises the upper triangle: a Jacobian that is not symmetric would give wrong
// Newton steps, so from then on it is LU. Compared scaled, s_ij = a_ij / sqrt(m_i m_j) with m_i
// the largest |a_ij| of row i, so that blocks of small entries (a pressure's) count as much as
// the stiffness: symmetric where |s_ij - s_ji| <= 1e-10.
void NewtonSolver::check_symmetric(Mat P) {
  PetscHandle<Mat> S;
  PH_PETSC(MatDuplicate(P, MAT_COPY_VALUES, S.out()));
  PetscHandle<Vec> m;
  PH_PETSC(MatCreateVecs(P, nullptr, m.out()));
  PH_PETSC(MatGetRowMaxAbs(P, m, nullptr));
  PetscScalar* v;
  PetscInt n;
  PH_PETSC(VecGetLocalSize(m, &n));
  PH_PETSC(VecGetArray(m, &v));
  for (PetscInt i = 0; i < n; ++i) v[i] = v[i] > 0.0 ? 1.0 / std::sqrt(v[i]) : 1.0;
  PH_PETSC(VecRestoreArray(m, &v));
  PH_PETSC(MatDiagonalScale(S, m, m));
  PetscBool symmetric = PETSC_FALSE;
  PH_PETSC(MatIsSymmetric(S, 1e-10, &symmetric));
  if (symmetric) return;
  KSP ksp;
  PC pc;
  PH_PETSC(SNESGetKSP(snes_, &ksp));
  PH_PETSC(KSPGetPC(ksp, &pc));
  PH_PETSC(PCSetType(pc, PCLU));
  PH_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  factorization_ = "lu";
  factorization_note_ = "ldlt gave way to lu at t = " + number_text(t_) + ": the Jacobian is not symmetric";
}

// A Newton step that reduced ||R|| by less than the reuse factor retires the Jacobian it used.
PetscErrorCode NewtonSolver::monitor(SNES, PetscInt, PetscReal norm, void* ctx) {
  auto* self = static_cast<NewtonSolver*>(ctx);
  std::vector<double>& h = self->history_;
  h.push_back(norm);
  if (self->reuse_ratio_ > 0.0 && h.size() >= 2 && h[h.size() - 1] > self->reuse_ratio_ * h[h.size() - 2])
    self->jacobian_valid_ = false;
  return 0;
}

// PETSc's test, with rtol relative to the caller's reference norm where there is one; iterates
// that cycle stop the solve, and a solve still running stop_grace after a stop signal is
// abandoned (collective: every rank takes the same decision).
PetscErrorCode NewtonSolver::converged(SNES snes, PetscInt it, PetscReal xnorm, PetscReal snorm, PetscReal fnorm,
                                       SNESConvergedReason* reason, void* ctx) {
  auto* self = static_cast<NewtonSolver*>(ctx);
  PetscCall(SNESConvergedDefault(snes, it, xnorm, snorm, fnorm, reason, nullptr));
  if (*reason == SNES_CONVERGED_ITERATING && fnorm <= self->rtol_ * self->reference_) {
    *reason = SNES_CONVERGED_FNORM_RELATIVE;
  }
  if (*reason == SNES_CONVERGED_ITERATING) {
    self->cycling_ = self->problem_.cycling(static_cast<int>(it), fnorm);
    if (!self->cycling_.empty()) *reason = SNES_DIVERGED_LOCAL_MIN;
  }
  if (*reason == SNES_CONVERGED_ITERATING && stop_overdue_anywhere(PetscObjectComm(reinterpret_cast<PetscObject>(snes)), self->stop_grace_)) {
    self->abandoned_ = true;
    *reason = SNES_DIVERGED_FUNCTION_COUNT;
  }
  return 0;
}

bool NewtonSolver::keep_jacobian() const {
  return (reuse_ratio_ > 0.0 || matrix_free_) && jacobian_valid_ && jacobian_parameter_ == problem_.jacobian_parameter();
}

void NewtonSolver::multiply_kept_jacobian(Vec x, Vec y) const {
  if (!keep_jacobian()) throw std::logic_error("multiply_kept_jacobian: no Jacobian is kept");
  PH_PETSC(MatMult(jacobian_, x, y));
}

NewtonResult NewtonSolver::solve(Vec U, double t, double reference, Vec initial) {
  reference_ = reference;
  // With a reference, rtol is relative to it alone (converged()): PETSc's own test, relative to
  // the solve's first residual, would let a poor prediction (a large first residual) loosen it.
  PetscReal atol, rtol, stol;
  PetscInt max_it, max_f;
  PH_PETSC(SNESGetTolerances(snes_, &atol, &rtol, &stol, &max_it, &max_f));
  PH_PETSC(SNESSetTolerances(snes_, atol, reference > 0.0 ? 0.0 : rtol_, stol, max_it, max_f));
  if (!keep_jacobian()) return solve_once(U, t, initial);
  // Started with a kept Jacobian: if that fails, retry the same step in Newton proper before
  // the caller cuts it.
  PH_PETSC(VecCopy(U, start_));
  NewtonResult res = solve_once(U, t, initial);
  if (res.converged || res.abandoned) return res;
  PH_PETSC(VecCopy(start_, U));
  NewtonResult fresh = solve_once(U, t, nullptr);
  fresh.iterations += res.iterations;
  fresh.linear_iterations += res.linear_iterations;
  return fresh;
}

NewtonResult NewtonSolver::solve_once(Vec U, double t, Vec initial) {
  t_ = t;
  history_.clear();
  abandoned_ = false;
  cycling_.clear();
  NewtonResult res;
  const auto t0 = std::chrono::steady_clock::now();
  const double assembly_before = problem_.assembly_seconds();
  if (initial) {
    PH_PETSC(SNESSetInitialFunction(snes_, initial));
    PH_PETSC(VecCopy(U, last_state_));
    last_admissible_ = true;
  }
  const PetscErrorCode ierr = SNESSolve(snes_, nullptr, U);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double assembly = problem_.assembly_seconds() - assembly_before;
  linear_s_ += std::max(0.0, total - assembly);
  SNESConvergedReason reason;
  SNESGetConvergedReason(snes_, &reason);
  PetscInt its = 0, lits = 0;
  SNESGetIterationNumber(snes_, &its);
  SNESGetLinearSolveIterations(snes_, &lits);
  res.iterations = static_cast<int>(its);
  res.linear_iterations = static_cast<int>(lits);
  res.residual_history = history_;
  res.converged = ierr == 0 && reason > 0;
  res.reason = ierr ? "PETSc error " + std::to_string(ierr) : SNESConvergedReasons[reason];
  res.abandoned = abandoned_;
  if (res.abandoned) res.reason = "abandoned after a stop signal";
  if (!cycling_.empty()) res.reason = cycling_;
  if (res.converged) {
    // The last iterate must be admissible too (SNES may stop on a small step); SNES has usually
    // evaluated the residual there already.
    PetscBool same = PETSC_FALSE;
    PH_PETSC(VecEqual(U, last_state_, &same));
    const bool admissible = same ? last_admissible_ : problem_.residual(U, t, residual_);
    if (!admissible) {
      res.converged = false;
      res.reason = "inverted element in the converged state";
    }
  }
  if (!res.converged) {  // the retry (a shorter step) starts afresh
    jacobian_valid_ = false;
    factor_stale_ = true;
  }
  return res;
}

double NewtonSolver::jacobian_megabytes() const {
  // PETSc 3.18's AIJ matrices report no memory in MatGetInfo: count the stored entries (a value
  // and a column index each) and the row offsets.
  MatInfo info;
  PH_PETSC(MatGetInfo(jacobian_, MAT_LOCAL, &info));
  PetscInt rows;
  PH_PETSC(MatGetLocalSize(jacobian_, &rows, nullptr));
  const double bytes = info.nz_allocated * (sizeof(PetscScalar) + sizeof(PetscInt)) + (rows + 1.0) * sizeof(PetscInt);
  return bytes / (1024.0 * 1024.0);
}

// The local rows of the matrix as compressed rows with global columns (the matrix keeps its
// preallocated pattern; the values go back in place).
void NewtonSolver::write_kept_jacobian(CheckpointFile& f) const {
  f.write("jacobian_kept", keep_jacobian() ? 1.0 : 0.0);
  if (!keep_jacobian()) return;
  f.write("jacobian_parameter", jacobian_parameter_);
  PetscInt begin, end;
  PH_PETSC(MatGetOwnershipRange(jacobian_, &begin, &end));
  std::vector<double> lengths, columns, values;
  for (PetscInt row = begin; row < end; ++row) {
    PetscInt n;
    const PetscInt* cols;
    const PetscScalar* vals;
    PH_PETSC(MatGetRow(jacobian_, row, &n, &cols, &vals));
    lengths.push_back(static_cast<double>(n));
    columns.insert(columns.end(), cols, cols + n);
    values.insert(values.end(), vals, vals + n);
    PH_PETSC(MatRestoreRow(jacobian_, row, &n, &cols, &vals));
  }
  f.write("jacobian_row_lengths", lengths);
  f.write("jacobian_columns", columns);
  f.write("jacobian_values", values);
}

void NewtonSolver::read_kept_jacobian(CheckpointFile& f) {
  jacobian_valid_ = false;
  if (!f.has("jacobian_kept") || f.read_scalar("jacobian_kept") == 0.0) return;
  PetscInt begin, end;
  PH_PETSC(MatGetOwnershipRange(jacobian_, &begin, &end));
  std::vector<double> lengths(static_cast<std::size_t>(end - begin));
  f.read("jacobian_row_lengths", lengths);
  std::size_t nnz = 0;
  for (double n : lengths) nnz += static_cast<std::size_t>(n);
  std::vector<double> columns(nnz), values(nnz);
  f.read("jacobian_columns", columns);
  f.read("jacobian_values", values);
  PH_PETSC(MatZeroEntries(jacobian_));
  std::vector<PetscInt> cols;
  std::size_t at = 0;
  for (PetscInt row = begin; row < end; ++row) {
    const auto n = static_cast<std::size_t>(lengths[static_cast<std::size_t>(row - begin)]);
    cols.assign(columns.begin() + static_cast<std::ptrdiff_t>(at), columns.begin() + static_cast<std::ptrdiff_t>(at + n));
    PH_PETSC(MatSetValues(jacobian_, 1, &row, static_cast<PetscInt>(n), cols.data(), values.data() + at, INSERT_VALUES));
    at += n;
  }
  PH_PETSC(MatAssemblyBegin(jacobian_, MAT_FINAL_ASSEMBLY));
  PH_PETSC(MatAssemblyEnd(jacobian_, MAT_FINAL_ASSEMBLY));
  jacobian_parameter_ = f.read_scalar("jacobian_parameter");
  jacobian_valid_ = true;
}

}  // namespace poroheart
