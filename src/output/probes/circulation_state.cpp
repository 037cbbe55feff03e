// circulation_state: one state of the scene's 0D circulation (a cavity's pressure, an arterial
// pressure, a flow), by its name in the model (poroheart models --describe TYPE lists them).
#include <algorithm>

#include "core/suggest.hpp"
#include "output/probe.hpp"
#include "output/probes/register.hpp"

namespace poroheart {
namespace {

class CirculationStateProbe : public Probe {
 public:
  explicit CirculationStateProbe(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.circulation != nullptr, block, "a circulation block");
    const std::string name = block.string("state");
    std::vector<std::string> names;
    for (const auto& s : scene.circulation->states()) names.push_back(s.name);
    const auto at = std::find(names.begin(), names.end(), name);
    if (at == names.end())
      block.child("state").fail("the circulation has no state '" + name + "'" + did_you_mean(name, names) +
                                "; its states: " + join(names));
    index_ = static_cast<int>(at - names.begin());
  }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    return {(*in.u)(in.problem->dofs().global_row(index_))};  // every rank holds the states
  }

 private:
  int index_ = 0;
};

}  // namespace

void register_circulation_state(Registry<Probe>& r) {
  r.add<CirculationStateProbe>("circulation_state", "a state of the 0D circulation (kPa or mm^3/s)", {},
                               {{"state", "the state's name in the circulation model (e.g. p_cavity, p_ar)"}});
}

}  // namespace poroheart
