#pragma once
// The mechanics stage: one Newton solve per step for the solid (and, with perfusion, the pore
// pressure of Darcy flow, monolithically), quasi-static or with inertia by one-step-theta.
//
// Inertia (endpoint form, DESIGN.md): with u_n, v_n, a_n of the last step,
//   v = (u - u_n)/(theta dt) - (1-theta)/theta v_n,   a = (v - v_n)/(theta dt) - (1-theta)/theta a_n
//     = shift u + a_hist,  shift = 1/(theta dt)^2,
//   a_hist = -shift u_n - v_n/(theta^2 dt) - (1-theta)/theta a_n.
// It starts from rest (v_0 = 0) with a_0 in equilibrium with the loads at t = 0.
#include "core/petsc_handle.hpp"
#include "physics/solid_problem.hpp"
#include "solve/newton.hpp"
#include "time/stage.hpp"

namespace poroheart {

class MechanicsStage : public Stage {
 public:
  MechanicsStage(SolidProblem& problem, NewtonSolver& newton, double theta);

  std::string name() const override;
  StageStep advance(double t, double dt) override;
  void commit() override;
  void restore() override;
  void state(CheckpointState& c) override;
  void report(RunSummary& s) const override;

  // The current state: the trial one after advance, the committed one after commit.
  Vec displacement() const { return U_; }  // with the pressure field, if any
  Vec velocity() const { return V_; }      // inertia only (else null)

 private:
  SolidProblem& problem_;
  NewtonSolver& newton_;
  double theta_;
  PetscHandle<Vec> U_, U_n_, R_;
  PetscHandle<Vec> U_older_;  // u_{n-1}, for the quasi-static predictor
  double dt_last_ = 0.0;
  PetscHandle<Vec> V_, A_, V_n_, A_n_, A_hist_;  // inertia
};

}  // namespace poroheart
