// The `boundary_conditions` block of a scene: conditions on named surfaces, each scaled in time.
#include <cmath>
#include <cstdlib>

#include "core/errors.hpp"
#include "mesh/topology.hpp"
#include "scene/readers.hpp"

namespace poroheart {
namespace {

// scale: linear | analytic | {cosine_ramp: T} | [[t, factor], ...]. `analytic` follows the
// verification solution's boundary factor.
TimeFunction read_scale(const ConfigNode& bc, double t_end, const std::shared_ptr<const AnalyticSolution>& analytic) {
  TimeFunction fn;
  auto node = bc.optional_child("scale");
  if (!node) return fn;
  if (node->is_scalar()) {
    const std::string kind = node->as_choice({"linear", "analytic"});
    if (kind == "linear") {
      fn.table = {{0.0, 0.0}, {t_end, 1.0}};
      return fn;
    }
    if (!analytic) node->fail("'analytic' needs a verification block naming an analytic solution");
    fn.exact = [analytic](double t) { return analytic->boundary_factor(t); };
    return fn;
  }
  if (node->is_map()) {  // {cosine_ramp: T}: 0.5 (1 - cos(pi t / T)) up to T, then 1 (the seed's inflow)
    const double T = node->number("cosine_ramp", Range::positive());
    fn.exact = [T](double t) { return t <= 0.0 ? 0.0 : (t < T ? 0.5 * (1.0 - std::cos(M_PI * t / T)) : 1.0); };
    return fn;
  }
  double last_t = -1e300;
  for (const auto& row : node->items()) {
    const auto v = row.as_numbers(2);
    if (v[0] <= last_t) row.fail("times in a scale table must increase");
    last_t = v[0];
    fn.table.emplace_back(v[0], v[1]);
  }
  if (fn.table.empty()) node->fail("expected 'linear' or a list of [t, factor] pairs");
  return fn;
}

std::array<bool, 3> read_components(const ConfigNode& bc, int dim) {
  std::array<bool, 3> c{true, true, dim == 3};
  auto node = bc.optional_child("components");
  if (!node) return c;
  c = {false, false, false};
  const std::vector<std::string> names = dim == 3 ? std::vector<std::string>{"x", "y", "z"}
                                                  : std::vector<std::string>{"x", "y"};
  for (const auto& item : node->items()) {
    const std::string s = item.as_choice(names);
    c[s[0] - 'x'] = true;
  }
  return c;
}

// A list of plain numbers (as opposed to expressions of t, x, y, z).
bool numbers_only(const ConfigNode& node) {
  if (!node.is_sequence()) return false;
  for (const auto& item : node.items()) {
    const std::string s = item.as_string();
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0') return false;
  }
  return true;
}

}  // namespace

Vec3 read_vector(const ConfigNode& node, int dim) {
  const auto v = node.as_numbers(static_cast<std::size_t>(dim));
  return Vec3(v[0], v[1], dim == 3 ? v[2] : 0.0);
}

std::vector<BoundaryCondition> read_boundary_conditions(const ConfigNode& node, const Mesh& mesh, const Scene& scene,
                                                        const std::shared_ptr<const AnalyticSolution>& analytic) {
  std::vector<BoundaryCondition> bcs;
  for (const auto& b : node.items()) {
    BoundaryCondition bc;
    bc.surface = b.string("surface");
    try {
      bc.tag = surface_tag(mesh, bc.surface);
    } catch (const InputError& e) {
      b.child("surface").fail(e.what());
    }
    const std::string type = b.child("type").as_choice(
        {"dirichlet", "pressure", "traction", "spring", "fluid_pressure", "fluid_inflow", "impervious"});
    const bool fluid = type == "fluid_pressure" || type == "fluid_inflow" || type == "impervious";
    if (fluid && !scene.solid.perfusion)
      b.child("type").fail("'" + type + "' is a fluid condition, but the scene has no perfusion block");
    if (type == "impervious") {  // no flux: the natural condition, nothing to assemble
      b.optional_child("scale");
      continue;
    }
    if (type == "fluid_pressure" || type == "fluid_inflow") {
      bc.kind = type == "fluid_pressure" ? BcKind::FluidPressure : BcKind::FluidInflow;
      bc.magnitude = b.number("value");
    } else if (type == "dirichlet") {
      bc.kind = BcKind::Dirichlet;
      bc.components = read_components(b, mesh.dim);
      if (auto v = b.optional_child("value")) {
        if (numbers_only(*v)) bc.value = read_vector(*v, mesh.dim);
        else bc.value_expressions = read_expressions(*v, mesh.dim, "the prescribed displacement (mm)");
      }
    } else if (type == "pressure") {
      bc.kind = BcKind::Pressure;
      bc.magnitude = b.number("value");
    } else if (type == "traction") {
      bc.kind = BcKind::Traction;
      bc.value = read_vector(b.child("value"), mesh.dim);
    } else {
      bc.kind = BcKind::Spring;
      bc.magnitude = b.number("stiffness", Range::non_negative());
      const std::string direction = b.choice("direction", "all", {"all", "normal", "tangential"});
      bc.direction = direction == "all"      ? SpringDirection::All
                     : direction == "normal" ? SpringDirection::Normal
                                             : SpringDirection::Tangential;
      bc.damping = b.number("damping", 0.0, Range::non_negative());
      if (bc.damping > 0.0 && !scene.solid.inertia)
        b.child("damping").fail("a dashpot acts on the velocity, which only solid.dynamics: inertia computes");
    }
    bc.scale = read_scale(b, scene.time.t_end, analytic);
    bcs.push_back(std::move(bc));
  }
  return bcs;
}

}  // namespace poroheart
