#pragma once
// The 0D circulation contract (4C cardiovascular0d, svMultiPhysics' coupled 0D): a lumped model
// of the blood outside the 3D cavities, written in conservation form, one equation per state,
//   d/dt q_i(y, V) + f_i(t, y) = 0,
// y: the model's states (pressures in kPa, flows in mm^3/s), V: the volumes (mm^3) of the 3D
// cavities the model is coupled to, in the order of cavities(). q holds the volumes (or volume-
// like contents, C p) of the compartments, f the flows between them; a state that is a cavity's
// pressure is the follower pressure on that cavity's wall, so the pressures are unknowns of the
// 3D Newton system and the equations with V in q are the constraints V_3D(u) = V_0D.
// Units: kPa, mm^3, s (resistances kPa s/mm^3, compliances mm^3/kPa, inertances kPa s^2/mm^3).
// The model is stateless: the coupling (src/coupling) owns y and steps it with one-step-theta.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace poroheart {

struct CirculationState {
  std::string name;  // as in probes.csv: "p_lv", "p_ar", ...
  std::string unit;
  double initial = 0.0;
};

// q(y, V), f(t, y) and their derivatives at one state.
struct CirculationTerms {
  Eigen::VectorXd q, f;
  Eigen::MatrixXd dq_dy, dq_dV, df_dy;
};

class CirculationModel {
 public:
  virtual ~CirculationModel() = default;
  // The 3D cavities the model needs (e.g. {"lv"} or {"lv", "rv"}).
  virtual std::vector<std::string> cavities() const = 0;
  virtual std::vector<CirculationState> states() const = 0;
  // For each cavity, the index in y of its pressure.
  virtual std::vector<int> cavity_pressures() const = 0;
  virtual void evaluate(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& V, CirculationTerms& out) const = 0;
  // The volume of blood in the 0D compartments (mm^3, without the 3D cavities' V): conserved
  // together with sum(V) by a closed loop; open models (a Windkessel to a reference pressure)
  // return NaN.
  virtual double compartment_volume(double, const Eigen::VectorXd&) const { return std::nan(""); }
};

}  // namespace poroheart
