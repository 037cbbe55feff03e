// The `output` block of a scene: where, how often and which fields (by default all the scene has).
#include <algorithm>

#include "scene/readers.hpp"

namespace poroheart {

OutputOptions read_output(const std::optional<ConfigNode>& out, const Scene& scene) {
  OutputOptions o;
  o.directory = out ? std::filesystem::path(out->string("directory", "out/" + scene.name))
                            : std::filesystem::path("out/" + scene.name);
  o.every = out ? out->integer("every", 1, Range::closed(1, 1e9)) : 1;
  o.vtu = out ? out->flag("vtu", true) : true;
  if (out && out->has("compression")) {
    const std::string c = out->child("compression").as_choice({"zlib", "lz4", "none"});
    o.compression = c == "lz4" ? io::Compression::LZ4 : c == "none" ? io::Compression::None : io::Compression::ZLib;
  }
  const std::vector<std::string> all_fields = {
      "displacement", "pressure",  "J",          "cauchy_stress",   "fibers",        "region",
      "porosity",     "fluid_content", "darcy_flux", "potential", "activation_time", "active_tension",
      "interface_traction", "contact"};
  const std::set<std::string> mechanics_fields = {"displacement", "J", "cauchy_stress", "fibers"};
  const std::set<std::string> ep_fields = {"potential", "activation_time"};
  const std::set<std::string> perfusion_fields = {"porosity", "fluid_content", "darcy_flux"};
  // The active tension: the electrophysiology's tension model (per node) or, without one, the
  // materials' activation models (per cell).
  const bool has_tension = scene.electrophysiology ? scene.electrophysiology->tension_model != nullptr
                                                : std::any_of(scene.materials.begin(), scene.materials.end(),
                                                              [](const Material& m) { return m.activation != nullptr; });
  if (out && out->has("fields")) {
    for (const auto& f : out->child("fields").items()) {
      const std::string name = f.as_choice(all_fields);
      if (perfusion_fields.count(name) && !scene.solid.perfusion) f.fail("'" + name + "' needs a perfusion block");
      if (name == "pressure" && !scene.solid.has_pressure())
        f.fail("this scene has no pressure field (no perfusion block, formulation is not 'mixed')");
      if (mechanics_fields.count(name) && !scene.mechanics) f.fail("'" + name + "' needs mechanics (a materials block)");
      if (ep_fields.count(name) && !scene.electrophysiology) f.fail("'" + name + "' needs an electrophysiology block");
      if (name == "interface_traction" && scene.interfaces.empty()) f.fail("'" + name + "' needs an interfaces block");
      if (name == "contact" && !scene.contact) f.fail("'contact' needs a contact interface (interfaces: kind: contact)");
      if (name == "active_tension" && !has_tension)
        f.fail(scene.electrophysiology ? "'active_tension' needs a tension_model in the electrophysiology block"
                                    : "'active_tension' needs a material with an activation model");
      o.fields.insert(name);
    }
  } else {
    o.fields = {all_fields.begin(), all_fields.end()};
    if (!scene.solid.perfusion)
      for (const auto& f : perfusion_fields) o.fields.erase(f);
    if (!scene.solid.has_pressure()) o.fields.erase("pressure");
    if (!scene.mechanics)
      for (const auto& f : mechanics_fields) o.fields.erase(f);
    if (!scene.electrophysiology)
      for (const auto& f : ep_fields) o.fields.erase(f);
    if (!has_tension) o.fields.erase("active_tension");
    if (scene.interfaces.empty()) o.fields.erase("interface_traction");
    if (!scene.contact) o.fields.erase("contact");
  }
  return o;
}

}  // namespace poroheart
