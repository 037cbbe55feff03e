// The one-step-theta stepper's predictor (solve/theta_stepper.hpp) on a linear two-dof oscillator
// M a + K u = f(t), backward Euler (theta = 1), equal steps. The load is made so that the
// discrete solution is a cubic in time: f(t_n) = M a_n + K c(t_n) with a_n the backward-Euler
// acceleration of the samples, (c(t_n) - 2 c(t_n - dt) + c(t_n - 2 dt)) / dt^2, and c(0) =
// c(-dt) = 0 (the start at rest: u_0 = 0, v_0 = 0). The predictor extrapolates the acceleration
// linearly, which for equal steps is the cubic through the last four states. The start is that
// of the cubic continued to t = -dt and -2 dt (v_0 = 0 as c(0) = c(-dt); a_0 = f(0) / M =
// c(-2 dt) / dt^2), so from the second step on (the first with a predictor) the prediction is
// exact and Newton has nothing left to do. A predictor of constant acceleration (the quadratic
// through three states) is not exact for a cubic: every step would take an iteration.
#include <gtest/gtest.h>
#include <petscmat.h>

#include <array>
#include <cmath>

#include "core/petsc_error.hpp"
#include "solve/theta_stepper.hpp"

namespace poroheart {
namespace {

constexpr double kDt = 0.01;
constexpr std::array<double, 2> kMass = {1.0, 2.0};
constexpr double kK[2][2] = {{3.0, -1.0}, {-1.0, 2.0}};

// The cubic c(t) = t (t + dt) (alpha + beta t) per dof: zero at t = 0 and t = -dt.
double cubic(int dof, double t) {
  const double alpha = dof == 0 ? 1.0 : -0.5, beta = dof == 0 ? 2.0 : 3.0;
  return t * (t + kDt) * (alpha + beta * t);
}

double sampled_acceleration(int dof, double t) {
  return (cubic(dof, t) - 2.0 * cubic(dof, t - kDt) + cubic(dof, t - 2.0 * kDt)) / (kDt * kDt);
}

double load(int dof, double t) {
  double f = kMass[dof] * sampled_acceleration(dof, t);
  for (int j = 0; j < 2; ++j) f += kK[dof][j] * cubic(j, t);
  return f;
}

class Oscillator : public ImplicitProblem {
 public:
  Oscillator() { order_ = {.index = {0, 1}, .size = 2}; }
  MPI_Comm comm() const override { return PETSC_COMM_SELF; }
  Vec create_vector() const override {
    Vec v;
    PH_PETSC(VecCreateSeq(PETSC_COMM_SELF, 2, &v));
    return v;
  }
  Mat create_matrix() const override {
    Mat m;
    PH_PETSC(MatCreateSeqAIJ(PETSC_COMM_SELF, 2, 2, 2, nullptr, &m));
    return m;
  }
  // R = M (shift U + a_hist) + K U - f(t).
  bool residual(Vec U, double t, Vec R) override {
    const PetscScalar *u, *ah;
    PetscScalar* r;
    PH_PETSC(VecGetArrayRead(U, &u));
    PH_PETSC(VecGetArrayRead(step_.a_hist, &ah));
    PH_PETSC(VecGetArray(R, &r));
    for (int i = 0; i < 2; ++i) {
      r[i] = kMass[i] * (step_.shift * u[i] + ah[i]) - load(i, t);
      for (int j = 0; j < 2; ++j) r[i] += kK[i][j] * u[j];
    }
    PH_PETSC(VecRestoreArray(R, &r));
    PH_PETSC(VecRestoreArrayRead(step_.a_hist, &ah));
    PH_PETSC(VecRestoreArrayRead(U, &u));
    return true;
  }
  void jacobian(Vec, double, Mat J) override {
    for (PetscInt i = 0; i < 2; ++i)
      for (PetscInt j = 0; j < 2; ++j) {
        const double v = kK[i][j] + (i == j ? step_.shift * kMass[i] : 0.0);
        PH_PETSC(MatSetValue(J, i, j, v, INSERT_VALUES));
      }
    PH_PETSC(MatAssemblyBegin(J, MAT_FINAL_ASSEMBLY));
    PH_PETSC(MatAssemblyEnd(J, MAT_FINAL_ASSEMBLY));
  }
  double jacobian_parameter() const override { return step_.shift; }
  std::vector<FieldRows> fields() const override { return {{"u", {0, 1}}}; }
  MatNullSpace near_null_space() const override { return nullptr; }
  double assembly_seconds() const override { return 0.0; }
  bool second_order() const override { return true; }
  void begin_step(const ThetaStep& step) override { step_ = step; }
  void apply_dirichlet(Vec, double) const override {}
  // M A = f(0) - K U.
  void initial_acceleration(Vec U, double t, Vec A) override {
    const PetscScalar* u;
    PetscScalar* a;
    PH_PETSC(VecGetArrayRead(U, &u));
    PH_PETSC(VecGetArray(A, &a));
    for (int i = 0; i < 2; ++i) {
      a[i] = load(i, t);
      for (int j = 0; j < 2; ++j) a[i] -= kK[i][j] * u[j];
      a[i] /= kMass[i];
    }
    PH_PETSC(VecRestoreArray(A, &a));
    PH_PETSC(VecRestoreArrayRead(U, &u));
  }
  const NaturalOrder& natural_order() const override { return order_; }

 private:
  ThetaStep step_;
  NaturalOrder order_;
};

TEST(ThetaStepper, PredictorIsExactForAMotionCubicInTime) {
  Oscillator problem;
  NewtonSolver newton(problem, {.rtol = 1e-10, .atol = 1e-12, .max_iterations = 10}, {});
  ThetaStepper stepper(problem, newton, 1.0);
  for (int n = 1; n <= 12; ++n) {
    const double t = (n - 1) * kDt;
    const NewtonResult res = stepper.step(t, kDt);
    ASSERT_TRUE(res.converged) << "step " << n << ": " << res.reason;
    stepper.commit();
    const PetscScalar* u;
    PH_PETSC(VecGetArrayRead(stepper.solution(), &u));
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(u[i], cubic(i, n * kDt), 1e-12) << "step " << n << ", dof " << i;
    PH_PETSC(VecRestoreArrayRead(stepper.solution(), &u));
    if (n == 1) EXPECT_GE(res.iterations, 1) << "the first step has no predictor";
    else EXPECT_EQ(res.iterations, 0) << "step " << n;
  }
}

}  // namespace
}  // namespace poroheart
