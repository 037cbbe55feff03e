// activation_time / potential: the activation time (s; -1 until the potential first crosses the
// threshold upwards) or the transmembrane potential (mV) of the monodomain at a point.
#include "output/probe.hpp"
#include "output/probes/register.hpp"

namespace poroheart {
namespace {

class ElectrophysiologyPoint : public Probe {
 public:
  explicit ElectrophysiologyPoint(bool activation_time) : activation_time_(activation_time) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.electrophysiology, block, "an electrophysiology block");
    point_ = read_probe_point(block, scene, name());
  }
  void bind(const ProbeInputs& in) override { tracked_ = in.ep->track_point(point_.here, point_.cell, point_.N, point_.X); }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    return {activation_time_ ? in.ep->point_activation_time(tracked_) : in.ep->point_potential(tracked_)};
  }

 private:
  bool activation_time_;
  ProbePoint point_;
  int tracked_ = -1;
};

struct ActivationTime : ElectrophysiologyPoint {
  explicit ActivationTime(const Params&) : ElectrophysiologyPoint(true) {}
};
struct Potential : ElectrophysiologyPoint {
  explicit Potential(const Params&) : ElectrophysiologyPoint(false) {}
};

}  // namespace

void register_electrophysiology_point(Registry<Probe>& r) {
  const std::vector<KeySpec> keys = {{"point", "a point [x, y, z] of the mesh (mm)"}};
  r.add<ActivationTime>("activation_time", "activation time of the monodomain at a point (s; -1 before)", {}, keys);
  r.add<Potential>("potential", "transmembrane potential of the monodomain at a point (mV)", {}, keys);
}

}  // namespace poroheart
