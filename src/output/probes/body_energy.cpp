// strain_energy / kinetic_energy: the stored energy int psi dV, or the kinetic energy
// v^T M v / 2 (inertia only), of the whole body (kPa mm^3 = uJ).
#include "output/probe.hpp"
#include "output/probes/register.hpp"
#include "output/solid_fields.hpp"

namespace poroheart {
namespace {

class StrainEnergy : public Probe {
 public:
  explicit StrainEnergy(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.mechanics, block, "mechanics (a materials block)");
  }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    return {strain_energy(*in.problem, in.mechanics->displacement(), in.t)};
  }
};

class KineticEnergy : public Probe {
 public:
  explicit KineticEnergy(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.mechanics, block, "mechanics (a materials block)");
    if (!scene.inertia) block.child("type").fail("'kinetic_energy' needs solid.dynamics: inertia");
  }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    return {kinetic_energy(*in.problem, in.mechanics->velocity())};
  }
};

}  // namespace

void register_body_energy(Registry<Probe>& r) {
  r.add<StrainEnergy>("strain_energy", "stored energy of the whole body, int psi dV (uJ)", {});
  r.add<KineticEnergy>("kinetic_energy", "kinetic energy of the whole body, v^T M v / 2 (uJ; inertia only)", {});
}

}  // namespace poroheart
