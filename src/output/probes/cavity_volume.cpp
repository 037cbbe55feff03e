// cavity_volume: the volume a wall surface encloses in the current configuration (mm^3), closed
// by the lid of its open rim or by planes through `origin` (coupling/cavity.hpp).
#include <memory>

#include "coupling/cavity.hpp"
#include "output/probe.hpp"
#include "output/probes/register.hpp"

namespace poroheart {
namespace {

class CavityVolume : public Probe {
 public:
  explicit CavityVolume(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.mechanics, block, "mechanics (a materials block)");
    tag_ = read_probe_surface(block, scene.mesh);
    surface_ = block.string("surface");
    if (auto o = block.optional_child("origin")) {
      const std::vector<double> x = o->as_numbers(3);
      origin_ = Vec3(x[0], x[1], x[2]);
    }
  }
  void bind(const ProbeInputs& in) override {
    wall_ = std::make_unique<CavitySurface>(in.mesh, in.problem->dofs(), tag_, origin_, 4,
                                            "probe '" + name() + "': the wall '" + surface_ + "'");
  }
  std::vector<double> evaluate(const ProbeInputs& in) const override { return {wall_->volume(std::cref(*in.u))}; }

 private:
  int tag_ = -1;
  std::string surface_;
  std::optional<Vec3> origin_;
  std::unique_ptr<CavitySurface> wall_;
};

}  // namespace

void register_cavity_volume(Registry<Probe>& r) {
  r.add<CavityVolume>("cavity_volume", "volume enclosed by a wall surface and the lid of its open rim (mm^3)", {},
                      {{"surface", "the cavity's wall (e.g. the endocardium), a named surface of the mesh"},
                       {"origin", "a point on the planes closing the wall (else the mean of its rim)"}});
}

}  // namespace poroheart
