// fibers: {rule: ldrb, endo: [..], epi, base, alpha_endo, alpha_epi, beta_endo, beta_epi}: the
// Laplace–Dirichlet rule-based fibers of Bayer et al. 2012 (fibers/rule_ldrb.hpp).
#include "core/errors.hpp"
#include "fibers/rule_ldrb.hpp"
#include "fibers/sources/register.hpp"
#include "mesh/topology.hpp"

namespace poroheart {
namespace {

class LdrbSource : public FiberSource {
 public:
  LdrbSource(const Params& p, const ConfigNode* block) : block_(*block) {
    const ConfigNode endo = block->child("endo");
    if (endo.is_scalar()) {
      r_.endo = {endo.as_string()};
    } else {
      for (const auto& e : endo.items()) r_.endo.push_back(e.as_string());
    }
    r_.epi = block->string("epi");
    r_.base = block->string("base");
    r_.alpha_endo = p["alpha_endo"];
    r_.alpha_epi = p["alpha_epi"];
    r_.beta_endo = p["beta_endo"];
    r_.beta_epi = p["beta_epi"];
  }
  FiberField build(const Mesh& mesh, MPI_Comm comm) const override {
    try {  // the surfaces, named at the block
      for (const auto& name : r_.endo) surface_tag(mesh, name);
      surface_tag(mesh, r_.epi);
      surface_tag(mesh, r_.base);
    } catch (const InputError& e) {
      block_.fail(e.what());
    }
    return ldrb_fibers(mesh, r_, comm);
  }

 private:
  ConfigNode block_;
  LdrbRule r_;
};

}  // namespace

void register_ldrb_rule(Registry<FiberSource>& r) {
  const LdrbRule d;
  const Range angle = Range::closed(-180, 180);
  r.add<LdrbSource>("ldrb", "Bayer et al. 2012 Laplace-Dirichlet rule-based fibers from named surfaces",
                    {{"alpha_endo", "deg", d.alpha_endo, angle, "helix angle, endocardium"},
                     {"alpha_epi", "deg", d.alpha_epi, angle, "helix angle, epicardium"},
                     {"beta_endo", "deg", d.beta_endo, angle, "transverse angle, endocardium"},
                     {"beta_epi", "deg", d.beta_epi, angle, "transverse angle, epicardium"}},
                    {{"endo", "the endocardial surface(s): a name or a list"},
                     {"epi", "the epicardial surface"},
                     {"base", "the basal surface"}});
}

}  // namespace poroheart
