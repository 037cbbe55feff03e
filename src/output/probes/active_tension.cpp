// active_tension: the tension of a region's activation model in the last step (kPa; where it
// varies in space, its volume mean over the region).
#include <algorithm>

#include "output/probe.hpp"
#include "output/probes/register.hpp"

namespace poroheart {
namespace {

class ActiveTension : public Probe {
 public:
  explicit ActiveTension(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.mechanics, block, "mechanics (a materials block)");
    const std::string region = block.string("region");
    const auto it = std::find_if(scene.materials.begin(), scene.materials.end(),
                                 [&](const Material& m) { return m.region == region; });
    if (it == scene.materials.end()) block.child("region").fail("no material for region '" + region + "'");
    if (!it->activation) block.child("region").fail("region '" + region + "' has no activation model");
    tag_ = it->tag;
  }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    return {in.activation ? in.activation->tension(tag_) : 0.0};
  }

 private:
  int tag_ = -1;
};

}  // namespace

void register_active_tension(Registry<Probe>& r) {
  r.add<ActiveTension>("active_tension", "active tension of a region's activation model (kPa)", {},
                       {{"region", "a region with a material that has an activation model"}});
}

}  // namespace poroheart
