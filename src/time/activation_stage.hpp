#pragma once
// The activation stage: each region's activation model over the step (time/region_activation.hpp),
// its tension handed to the solid before the mechanics stage solves.
#include <vector>

#include "time/region_activation.hpp"
#include "time/stage.hpp"

namespace poroheart {

class ActivationStage : public Stage {
 public:
  // One RegionActivation per material with an activation model.
  ActivationStage(SolidProblem& problem, const CellIntegratorOptions& options);

  // activation_ode, or activation_prescribed when no region's model has ODE states.
  std::string name() const override;
  StageStep advance(double t, double dt) override;
  void commit() override;
  void state(CheckpointState& c) override;

  bool empty() const { return regions_.empty(); }
  // The tension (kPa) of region `tag` in the last step (0 if it has no activation model).
  double tension(int tag) const;

 private:
  std::vector<RegionActivation> regions_;
};

}  // namespace poroheart
