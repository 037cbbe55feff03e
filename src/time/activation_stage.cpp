#include "time/activation_stage.hpp"

namespace poroheart {

ActivationStage::ActivationStage(SolidProblem& problem, const CellIntegratorOptions& options) {
  for (const auto& m : problem.materials())
    if (m.activation) regions_.emplace_back(m, problem, options);
}

std::string ActivationStage::name() const {
  for (const auto& r : regions_)
    if (r.integrates_ode()) return "activation_ode";
  return "activation_prescribed";
}

StageStep ActivationStage::advance(double t, double dt) {
  for (auto& r : regions_) r.step(t, dt);  // from the committed state, so a cut step needs no restore
  return {};
}

void ActivationStage::commit() {
  for (auto& r : regions_) r.commit();
}

void ActivationStage::state(CheckpointState& c) {
  for (std::size_t i = 0; i < regions_.size(); ++i) regions_[i].state(c, "activation_" + std::to_string(i) + "_");
}

double ActivationStage::tension(int tag) const {
  for (const auto& r : regions_)
    if (r.material().tag == tag) return r.tension();
  return 0.0;
}

}  // namespace poroheart
