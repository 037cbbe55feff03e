// The `fibers` block of a scene and a material's uniform frame.
#include "core/errors.hpp"
#include "fibers/dti_import.hpp"
#include "fibers/rule_ellipsoid.hpp"
#include "fibers/rule_ldrb.hpp"
#include "fibers/vector_import.hpp"
#include "mesh/topology.hpp"
#include "scene/readers.hpp"

namespace poroheart {

FiberFrame read_frame(const ConfigNode& node) {
  FiberFrame fr;
  const auto fv = node.child("f").as_numbers(3);
  Vec3 f(fv[0], fv[1], fv[2]);
  if (f.norm() < 1e-12) node.child("f").fail("the fiber direction must not be zero");
  f.normalize();
  Vec3 s = f.unitOrthogonal();
  if (node.has("s")) {
    const auto sv = node.child("s").as_numbers(3);
    s = Vec3(sv[0], sv[1], sv[2]);
    s -= s.dot(f) * f;  // Gram–Schmidt: the sheet is made orthogonal to the fiber
    if (s.norm() < 1e-12) node.child("s").fail("the sheet direction must not be parallel to the fiber");
    s.normalize();
  }
  fr.f = f;
  fr.s = s;
  fr.n = f.cross(s);
  return fr;
}

// fibers: the fiber field of the whole mesh, from a rule or a file:
//   {rule: ellipsoid, rs_endo: 7, rs_epi: 10, rl_endo: 17, rl_epi: 20, alpha_endo: 90, alpha_epi: -90}
//   {rule: ldrb, endo: [endo], epi: epi, base: base, alpha_endo: 60, alpha_epi: -60, beta_endo: 0, beta_epi: 0}
std::shared_ptr<const FiberField> build_fiber_field(const ConfigNode& node, const Mesh& mesh) {
  auto field = std::make_shared<FiberField>();
  const int sources = node.has("rule") + node.has("file") + node.has("lon") + node.has("dti");
  if (sources != 1)
    node.fail("expected exactly one fiber source: rule (ellipsoid | ldrb), file (a .vtu with fiber/sheet "
              "arrays), lon (an openCARP .lon file) or dti (a NIfTI tensor or eigenvector image)");
  // The import's own errors (inside the file) are reported at this config node; the config's
  // (a missing file, a bad option) name their key already.
  auto import = [&](auto&& read) {
    try {
      *field = read();
    } catch (const InputError& e) {
      node.fail(e.what());
    }
    return field;
  };
  if (node.has("file")) {
    const auto file = node.existing_file("file");
    const std::string fiber = node.string("fiber_array", "fiber"), sheet = node.string("sheet_array", "sheet");
    return import([&] { return fibers_from_vtu(mesh, file, fiber, sheet); });
  }
  if (node.has("lon")) {
    const auto file = node.existing_file("lon");
    return import([&] { return fibers_from_lon(mesh, file); });
  }
  if (node.has("dti")) {
    DtiOptions o;
    o.image = node.existing_file("dti");
    o.kind = node.choice("kind", std::string("tensor"), {"tensor", "vector"}) == "tensor" ? DtiOptions::Tensor
                                                                                        : DtiOptions::Vector;
    if (node.has("fa")) o.fa = node.existing_file("fa");
    o.fa_min = node.number("fa_min", 0.0, Range::closed(0.0, 1.0));
    o.interpolation = node.choice("interpolation", std::string("log_euclidean"), {"log_euclidean", "nearest"}) ==
                              "nearest"
                          ? DtiOptions::Nearest
                          : DtiOptions::LogEuclidean;
    o.components = node.choice("components", std::string("world"), {"world", "voxel"}) == "voxel"
                       ? DtiOptions::VoxelAxes
                       : DtiOptions::WorldAxes;
    if (node.has("transform")) {  // image world (mm) -> mesh (mm), 4x4 row-major
      const auto t = node.child("transform").as_numbers(16);
      for (int i = 0; i < 16; ++i) o.transform(i / 4, i % 4) = t[static_cast<std::size_t>(i)];
    }
    return import([&] { return fibers_from_dti(mesh, o); });
  }
  const std::string rule = node.child("rule").as_choice({"ellipsoid", "ldrb"});
  if (rule == "ellipsoid") {
    EllipsoidRule r;
    r.rs_endo = node.number("rs_endo", r.rs_endo, Range::positive());
    r.rs_epi = node.number("rs_epi", r.rs_epi, Range::positive());
    r.rl_endo = node.number("rl_endo", r.rl_endo, Range::positive());
    r.rl_epi = node.number("rl_epi", r.rl_epi, Range::positive());
    r.alpha_endo = node.number("alpha_endo", r.alpha_endo, Range::closed(-180, 180));
    r.alpha_epi = node.number("alpha_epi", r.alpha_epi, Range::closed(-180, 180));
    if (r.rs_epi <= r.rs_endo || r.rl_epi <= r.rl_endo) node.fail("the epicardial radii must exceed the endocardial ones");
    field->location = FiberField::Location::Rule;
    field->rule = [r](const Vec3& X) { return ellipsoid_frame(r, X); };
    field->source = "rule ellipsoid (Land et al. 2015, Problem 3)";
    return field;
  }
  LdrbRule r;
  const ConfigNode endo = node.child("endo");
  if (endo.is_scalar()) r.endo = {endo.as_string()};
  else
    for (const auto& e : endo.items()) r.endo.push_back(e.as_string());
  r.epi = node.string("epi");
  r.base = node.string("base");
  r.alpha_endo = node.number("alpha_endo", r.alpha_endo, Range::closed(-180, 180));
  r.alpha_epi = node.number("alpha_epi", r.alpha_epi, Range::closed(-180, 180));
  r.beta_endo = node.number("beta_endo", r.beta_endo, Range::closed(-180, 180));
  r.beta_epi = node.number("beta_epi", r.beta_epi, Range::closed(-180, 180));
  try {
    for (const auto& name : r.endo) surface_tag(mesh, name);
    surface_tag(mesh, r.epi);
    surface_tag(mesh, r.base);
  } catch (const InputError& e) {
    node.fail(e.what());
  }
  *field = ldrb_fibers(mesh, r);
  return field;
}

}  // namespace poroheart
