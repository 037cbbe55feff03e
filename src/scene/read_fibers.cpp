// The `fibers` block of a scene (a source of the fiber-source registry, fibers/sources/) and a
// material's uniform frame.
#include <algorithm>
#include <map>

#include "core/collectively.hpp"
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

std::shared_ptr<const FiberField> build_fiber_field(const ConfigNode& node, const Mesh& mesh,
                                                    const Registry<FiberSource>& sources, MPI_Comm comm) {
  const int given = node.has("rule") + node.has("file") + node.has("lon") + node.has("dti");
  if (given != 1)
    node.fail("expected exactly one fiber source: rule (ellipsoid | ldrb), file (a .vtu with fiber/sheet "
              "arrays), lon (an openCARP .lon file) or dti (a NIfTI tensor or eigenvector image)");
  // A file names its source by its key; a rule by its value (any source that is not a file's).
  const std::map<std::string, std::string> file_sources = {{"file", "vtu"}, {"lon", "lon"}, {"dti", "dti"}};
  std::string name;
  for (const auto& [key, source] : file_sources)
    if (node.has(key)) name = source;
  if (name.empty()) {
    std::vector<std::string> rules;
    for (const auto& n : sources.names())
      if (std::none_of(file_sources.begin(), file_sources.end(), [&](const auto& f) { return f.second == n; }))
        rules.push_back(n);
    name = node.child("rule").as_choice(rules);
  }
  const auto& entry = sources.find(name);
  const std::unique_ptr<FiberSource> source = entry.make(read_params(node, entry.params), &node);
  FiberField field;
  collectively(comm, [&] { field = source->build(mesh, comm); });  // a file's error may show on some ranks only
  return std::make_shared<const FiberField>(std::move(field));
}

}  // namespace poroheart
