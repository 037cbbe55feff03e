// pressure: the pressure field (pore pressure with perfusion, the incompressibility multiplier of
// the mixed formulation) at a material point, interpolated linearly on its cell's corners (kPa).
#include "fem/reference_element.hpp"
#include "mesh/cell_geometry.hpp"
#include "output/probe.hpp"
#include "output/probes/register.hpp"

namespace poroheart {
namespace {

class PointPressure : public Probe {
 public:
  explicit PointPressure(const Params&) {}
  void setup(const ConfigNode& block, const ProbeScene& scene) override {
    require(scene.mechanics, block, "mechanics (a materials block)");
    point_ = read_probe_point(block, scene, name());
    if (!scene.pressure_field)
      block.child("type").fail("this scene has no pressure field (no perfusion block, formulation is not 'mixed')");
    // The corner shape functions of the linear cell at the point's reference coordinates.
    if (!point_.here) return;
    const Mesh& mesh = scene.mesh;
    Eigen::Vector3d xi;
    reference_coordinates(mesh.cells.type, cell_coordinates(mesh, point_.cell), point_.X, xi);
    corner_N_ = shape_functions(linear_type(mesh.cells.type), xi).N;
  }
  std::vector<double> evaluate(const ProbeInputs& in) const override {
    const DofLayout& d = in.problem->dofs();
    double p = 0.0;
    if (point_.here) {
      const auto c = in.mesh.cells.cell(point_.cell);
      for (int a = 0; a < corner_count(in.mesh.cells.type); ++a) p += corner_N_[a] * (*in.u)(d.p_dof[c[a]]);
    }
    return {in.sum(p)};
  }

 private:
  ProbePoint point_;
  Eigen::VectorXd corner_N_;
};

}  // namespace

void register_point_pressure(Registry<Probe>& r) {
  r.add<PointPressure>("pressure", "pressure (pore pressure or the mixed multiplier) at a material point (kPa)", {},
                       {{"point", "the material point [x, y, z] in the reference configuration (mm)"}});
}

}  // namespace poroheart
