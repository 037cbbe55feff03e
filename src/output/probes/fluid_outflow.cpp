// fluid_outflow: the fluid volume rate that leaves through a surface in the last step (mm^3/s).
// The pressure rows of the raw residual hold, at prescribed-pressure nodes, the fluid volume that
// left through them during the step (zero at free nodes); a prescribed inflow on the surface is
// counted from its condition. These rows sum to minus the change of stored fluid by construction,
// whatever the porosity or permeability law: the balance against them shows that Newton converged
// (a solver check), not that the physics is right; darcy_outflow is the independent one.
#include "mesh/topology.hpp"
#include "output/probe.hpp"
#include "output/probes/register.hpp"
#include "output/solid_fields.hpp"

namespace poroheart {
namespace {

class FluidOutflow : public Probe {
 public:
  explicit FluidOutflow(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.mechanics, block, "mechanics (a materials block)");
    require(scene.perfusion, block, "a perfusion block");
    tag_ = read_probe_surface(block, scene.mesh);
    nodes_ = surface_nodes(scene.mesh, tag_);
  }
  bool needs_reactions() const override { return true; }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    const double inflow = prescribed_inflow(*in.problem, tag_, in.t);
    const DofLayout& d = in.problem->dofs();
    double volume = 0.0;
    for (auto n : nodes_)
      if (in.owns(n) && d.p_dof[n] >= 0) volume += in.residual(d.p_dof[n]);
    volume = in.sum(volume);
    return {in.dt > 0.0 ? volume / in.dt - inflow : 0.0};
  }

 private:
  int tag_ = -1;
  std::vector<std::int64_t> nodes_;
};

}  // namespace

void register_fluid_outflow(Registry<Probe>& r) {
  r.add<FluidOutflow>("fluid_outflow",
                      "fluid volume rate out through a surface over the last step from the residual rows of its "
                      "drained nodes: a solver check (mm^3/s)",
                      {},
                      {{"surface", "a named surface of the mesh"}});
}

}  // namespace poroheart
