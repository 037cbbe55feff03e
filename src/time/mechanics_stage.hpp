#pragma once
// The mechanics stage: one Newton solve per step for the solid (and, with perfusion, the pore
// pressure of Darcy flow, monolithically), quasi-static or with inertia, advanced by the
// one-step-theta stepper (solve/theta_stepper.hpp). With a 0D circulation, the solve is that of
// the coupled problem (coupling/circulation_problem.hpp): the solid and the 0D states together.
#include "coupling/circulation_problem.hpp"
#include "coupling/contact_problem.hpp"
#include "coupling/tied_problem.hpp"
#include "physics/solid_problem.hpp"
#include "solve/newton.hpp"
#include "solve/theta_stepper.hpp"
#include "time/stage.hpp"

namespace poroheart {

class MechanicsStage : public Stage {
 public:
  // newton solves `circulation`, `tying` or `contact` if there is one (one at most), else `problem`.
  MechanicsStage(SolidProblem& problem, NewtonSolver& newton, double theta, CirculationProblem* circulation = nullptr,
                 TiedProblem* tying = nullptr, ContactProblem* contact = nullptr);

  std::string name() const override;
  StageStep advance(double t, double dt) override;
  void commit() override;
  void restore() override;
  void state(CheckpointState& c) override;
  void report(RunSummary& s) const override;

  // The current state: the trial one after advance, the committed one after commit.
  Vec displacement() const { return stepper_.solution(); }  // with the pressure field, if any
  Vec velocity() const { return stepper_.velocity(); }      // inertia only (else null)
  CirculationProblem* circulation() const { return circulation_; }  // null without one
  ContactProblem* contact() const { return contact_; }              // null without one

 private:
  SolidProblem& problem_;
  CirculationProblem* circulation_;
  TiedProblem* tying_;
  ContactProblem* contact_;
  NewtonSolver& newton_;
  ThetaStepper stepper_;
};

}  // namespace poroheart
