#include "time/monodomain_stage.hpp"

namespace poroheart {

std::string MonodomainStage::name() const {
  return ep_.options().tension_model ? "cell_ode+tension+monodomain_diffusion" : "cell_ode+monodomain_diffusion";
}

StageStep MonodomainStage::advance(double t, double dt) {
  ep_.advance(t, dt);
  if (solid_ && ep_.options().tension_model) solid_->set_cell_tensions(ep_.cell_tensions());
  return {};
}

void MonodomainStage::report(RunSummary& s) const {
  s.cell_stage_s = ep_.cell_stage_seconds();
  s.ep_diffusion_s = ep_.diffusion_seconds();
  s.ep_linear_iterations = ep_.linear_iterations();
}

}  // namespace poroheart
