#pragma once
// The electrophysiology stage: the monodomain over the step in splitting steps (each: the cell
// ODEs at every node, then diffusion), its tension per cell handed to the solid when a tension
// model is chained. The coupling is one-way (tension from the reference potential; no stretch
// feedback), so it stays stable as dt shrinks.
#include "physics/monodomain.hpp"
#include "physics/solid_problem.hpp"
#include "time/stage.hpp"

namespace poroheart {

class MonodomainStage : public Stage {
 public:
  // solid: the problem that takes the tension (null: electrophysiology alone).
  MonodomainStage(Monodomain& ep, SolidProblem* solid) : ep_(ep), solid_(solid) {}

  // cell_ode(+tension)+monodomain_diffusion: one stage, split inside each splitting step.
  std::string name() const override;
  StageStep advance(double t, double dt) override;
  void commit() override { ep_.commit(); }
  void restore() override { ep_.restore(); }
  void state(CheckpointState& c) override { ep_.state(c); }
  void report(RunSummary& s) const override;

 private:
  Monodomain& ep_;
  SolidProblem* solid_;
};

}  // namespace poroheart
