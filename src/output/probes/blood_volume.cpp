// blood_volume: the blood in a closed-loop circulation (mm^3): the 3D cavities' volumes plus the
// 0D compartments' (CirculationModel::compartment_volume). Conserved by the theta-step to the
// Newton tolerance (coupling/circulation_step.hpp): the check of mass conservation.
#include <cmath>

#include "output/probe.hpp"
#include "output/probes/register.hpp"

namespace poroheart {
namespace {

class BloodVolume : public Probe {
 public:
  explicit BloodVolume(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.circulation != nullptr, block, "a circulation block");
    if (std::isnan(scene.circulation->compartment_volume(0.0, Eigen::VectorXd::Zero(
            static_cast<Eigen::Index>(scene.circulation->states().size())))))
      block.child("type").fail("'blood_volume' needs a closed-loop circulation; this one exchanges blood with a "
                               "reference pressure, so its volume is not conserved");
  }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    const CirculationProblem& c = *in.mechanics->circulation();
    const DofLayout& d = in.problem->dofs();
    Eigen::VectorXd y(d.n_globals);
    for (int i = 0; i < d.n_globals; ++i) y(i) = (*in.u)(d.global_row(i));
    return {c.model().compartment_volume(in.t, y) + c.volumes(*in.u).sum()};
  }
};

}  // namespace

void register_blood_volume(Registry<Probe>& r) {
  r.add<BloodVolume>("blood_volume", "the blood volume of a closed-loop circulation, cavities and compartments (mm^3)",
                     {});
}

}  // namespace poroheart
