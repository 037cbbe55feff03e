// darcy_outflow: the fluid volume rate out through a surface (mm^3/s), int Q.N dA with the Darcy
// flux Q = -(K / mu_f) Grad p of the solution at the surface's quadrature points. Unlike
// fluid_outflow (the residual rows of the drained nodes, a check that Newton converged), it is
// computed from the fields alone: the stored fluid's change against its time integral checks the
// mass balance itself (tests/verification/poroelastic.py, balance).
#include "mesh/topology.hpp"
#include "output/probe.hpp"
#include "output/probes/register.hpp"
#include "output/solid_fields.hpp"

namespace poroheart {
namespace {

class DarcyOutflow : public Probe {
 public:
  explicit DarcyOutflow(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.mechanics, block, "mechanics (a materials block)");
    require(scene.perfusion, block, "a perfusion block");
    tag_ = read_probe_surface(block, scene.mesh);
  }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    return {darcy_outflow(*in.problem, in.mechanics->displacement(), tag_)};
  }

 private:
  int tag_ = -1;
};

}  // namespace

void register_darcy_outflow(Registry<Probe>& r) {
  r.add<DarcyOutflow>("darcy_outflow", "fluid volume rate out through a surface from the Darcy flux, int Q.N dA (mm^3/s)",
                      {}, {{"surface", "a named surface of the mesh"}});
}

}  // namespace poroheart
