#pragma once
// One-step-theta on a 0D circulation model's conservation form (models/circulation_model.hpp),
//   d/dt q(y, V) + f(t, y) = 0,
// as the content difference plus theta-weighted flows (the form of the Darcy term,
// solve/implicit_problem.hpp), over [t_n, t_{n+1}]:
//   r(y, V) = q(y, V) - q(y_n, V_n) + dt [theta f(t_{n+1}, y) + (1 - theta) f(t_n, y_n)] = 0.
// A closed loop's total content telescopes: the flows cancel in the sum of its equations, so the
// blood volume is conserved to the Newton tolerance whatever dt and theta.
#include "models/circulation_model.hpp"

namespace poroheart {

struct CirculationResidual {
  Eigen::VectorXd r;
  Eigen::MatrixXd dr_dy, dr_dV;
};

class CirculationStep {
 public:
  explicit CirculationStep(const CirculationModel& model) : model_(model) {}
  // The step from the accepted (y_n, V_n) at t_n to t_n + dt.
  void begin(double t_n, double dt, double theta, const Eigen::VectorXd& y_n, const Eigen::VectorXd& V_n);
  void residual(const Eigen::VectorXd& y, const Eigen::VectorXd& V, CirculationResidual& out) const;
  const CirculationModel& model() const { return model_; }

 private:
  const CirculationModel& model_;
  double t_ = 0.0, dt_ = 0.0, theta_ = 1.0;
  Eigen::VectorXd q_n_, f_n_;  // at the step's start
};

// The model alone over [t_n, t_n + dt] with prescribed cavity volumes V_n -> V (a Newton solve on
// r(y) = 0, to a step |dy| <= tol (1 + |y|)): the 0D verification and the pre-run of a circulation's start.
// Returns false if Newton did not converge in 50 iterations.
bool advance_alone(const CirculationModel& model, double t_n, double dt, double theta, const Eigen::VectorXd& V_n,
                   const Eigen::VectorXd& V, Eigen::VectorXd& y, double tol = 1e-12);

}  // namespace poroheart
