// fluid_mass: the fluid in the whole tissue, rho_f int J phi dV (kg).
#include "output/probe.hpp"
#include "output/probes/register.hpp"
#include "output/solid_fields.hpp"

namespace poroheart {
namespace {

class FluidMass : public Probe {
 public:
  explicit FluidMass(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.mechanics, block, "mechanics (a materials block)");
    require(scene.perfusion, block, "a perfusion block");
  }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    return {fluid_mass(*in.problem, in.mechanics->displacement())};
  }
};

}  // namespace

void register_fluid_mass(Registry<Probe>& r) {
  r.add<FluidMass>("fluid_mass", "fluid mass in the tissue, rho_f int J phi dV (kg)", {});
}

}  // namespace poroheart
