// reaction_force: the force the supports exert on the body through a surface, -(f_int - f_ext)
// summed over the surface's nodes (N; kPa mm^2 = mN).
#include "mesh/topology.hpp"
#include "output/probe.hpp"
#include "output/probes/register.hpp"

namespace poroheart {
namespace {

class ReactionForce : public Probe {
 public:
  explicit ReactionForce(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.mechanics, block, "mechanics (a materials block)");
    nodes_ = surface_nodes(scene.mesh, read_probe_surface(block, scene.mesh));
  }
  int width(int dim) const override { return dim; }
  bool needs_reactions() const override { return true; }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    const DofLayout& d = in.problem->dofs();
    Vec3 f = Vec3::Zero();
    for (auto n : nodes_)
      if (in.owns(n))
        for (int k = 0; k < d.ncomp; ++k) f[k] -= in.residual(d.u_dof[n] + k);
    f = in.sum(f);
    return std::vector<double>(f.data(), f.data() + in.mesh.dim);
  }

 private:
  std::vector<std::int64_t> nodes_;
};

}  // namespace

void register_reaction_force(Registry<Probe>& r) {
  r.add<ReactionForce>("reaction_force", "force of the supports on the body through a surface (columns NAME.x, .y, .z)",
                       {}, {{"surface", "a named surface of the mesh"}});
}

}  // namespace poroheart
