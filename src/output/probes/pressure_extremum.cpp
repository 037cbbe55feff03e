// pressure_max / pressure_min: the largest / smallest nodal value of the pressure field, over all
// pressure nodes or those of a region's cells (kPa).
#include <algorithm>

#include "core/errors.hpp"
#include "mesh/topology.hpp"
#include "output/probe.hpp"
#include "output/probes/register.hpp"

namespace poroheart {
namespace {

class PressureExtremum : public Probe {
 public:
  explicit PressureExtremum(bool max) : max_(max) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.mechanics, block, "mechanics (a materials block)");
    require(scene.pressure_field, block, "a pressure field (a perfusion block or the mixed formulation)");
    auto r = block.optional_child("region");
    if (!r) return;
    int tag = -1;
    try {
      tag = region_tag(scene.mesh, r->as_string());
    } catch (const InputError& e) {
      r->fail(e.what());
    }
    const Mesh& mesh = scene.mesh;
    for (std::size_t c = 0; c < mesh.cells.tags.size(); ++c)
      if (mesh.cells.tags[c] == tag)
        for (auto n : mesh.cells.cell(c)) region_nodes_.push_back(n);
    std::sort(region_nodes_.begin(), region_nodes_.end());
    region_nodes_.erase(std::unique(region_nodes_.begin(), region_nodes_.end()), region_nodes_.end());
    whole_mesh_ = false;
  }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    const DofLayout& d = in.problem->dofs();
    double v = max_ ? -1e300 : 1e300;
    auto take = [&](std::int64_t n) {
      if (in.owns(n) && d.p_dof[n] >= 0) v = max_ ? std::max(v, (*in.u)(d.p_dof[n])) : std::min(v, (*in.u)(d.p_dof[n]));
    };
    if (whole_mesh_)
      for (std::size_t n = 0; n < in.mesh.X.size(); ++n) take(static_cast<std::int64_t>(n));
    else
      for (auto n : region_nodes_) take(n);
    return {max_ ? in.max(v) : in.min(v)};
  }

 private:
  bool max_;
  bool whole_mesh_ = true;
  std::vector<std::int64_t> region_nodes_;
};

struct PressureMax : PressureExtremum {
  explicit PressureMax(const Params&) : PressureExtremum(true) {}
};
struct PressureMin : PressureExtremum {
  explicit PressureMin(const Params&) : PressureExtremum(false) {}
};

}  // namespace

void register_pressure_extremum(Registry<Probe>& r) {
  const std::vector<KeySpec> keys = {{"region", "optional: only the nodes of this region's cells"}};
  r.add<PressureMax>("pressure_max", "largest nodal pressure (kPa)", {}, keys);
  r.add<PressureMin>("pressure_min", "smallest nodal pressure (kPa)", {}, keys);
}

}  // namespace poroheart
