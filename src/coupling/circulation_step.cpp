#include "coupling/circulation_step.hpp"

namespace poroheart {

void CirculationStep::begin(double t_n, double dt, double theta, const Eigen::VectorXd& y_n,
                            const Eigen::VectorXd& V_n) {
  t_ = t_n + dt;
  dt_ = dt;
  theta_ = theta;
  CirculationTerms at_n;
  model_.evaluate(t_n, y_n, V_n, at_n);
  q_n_ = at_n.q;
  f_n_ = at_n.f;
}

void CirculationStep::residual(const Eigen::VectorXd& y, const Eigen::VectorXd& V, CirculationResidual& out) const {
  CirculationTerms at;
  model_.evaluate(t_, y, V, at);
  out.r = at.q - q_n_ + dt_ * (theta_ * at.f + (1.0 - theta_) * f_n_);
  out.dr_dy = at.dq_dy + dt_ * theta_ * at.df_dy;
  out.dr_dV = at.dq_dV;
}

bool advance_alone(const CirculationModel& model, double t_n, double dt, double theta, const Eigen::VectorXd& V_n,
                   const Eigen::VectorXd& V, Eigen::VectorXd& y, double tol) {
  CirculationStep step(model);
  step.begin(t_n, dt, theta, y, V_n);
  CirculationResidual res;
  for (int it = 0; it < 50; ++it) {
    step.residual(y, V, res);
    const Eigen::VectorXd dy = res.dr_dy.fullPivLu().solve(res.r);
    y -= dy;
    if (dy.norm() <= tol * (1.0 + y.norm())) return true;
  }
  return false;
}

}  // namespace poroheart
