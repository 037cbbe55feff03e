// contact_force / contact_area: of the scene's contact interface, the resultant force of the
// contact on the slave body (a vector, mN per mm of thickness in 2D), and the length of the slave
// surface in contact (the active nodes' shares, mm).
#include "output/probe.hpp"
#include "output/probes/register.hpp"
#include "time/mechanics_stage.hpp"

namespace poroheart {
namespace {

class ContactProbe : public Probe {
 public:
  explicit ContactProbe(bool force) : force_(force) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.contact, block, "a contact interface (interfaces: kind: contact)");
  }
  int width(int dim) const override { return force_ ? dim : 1; }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    const ContactState s = in.mechanics->contact()->state(in.mechanics->displacement());  // collective
    if (force_) return {s.force(0), s.force(1)};
    return {s.area};
  }

 private:
  bool force_;
};

class ContactForce : public ContactProbe {
 public:
  explicit ContactForce(const Params&) : ContactProbe(true) {}
};

class ContactArea : public ContactProbe {
 public:
  explicit ContactArea(const Params&) : ContactProbe(false) {}
};

}  // namespace

void register_contact(Registry<Probe>& r) {
  r.add<ContactForce>("contact_force", "resultant contact force on the slave body (mN, per mm of thickness in 2D)", {}, {});
  r.add<ContactArea>("contact_area", "length (2D) of the slave surface in contact (mm)", {}, {});
}

}  // namespace poroheart
