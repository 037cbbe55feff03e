// fibers: {rule: ellipsoid, rs_endo, rs_epi, rl_endo, rl_epi, alpha_endo, alpha_epi}: the fiber
// rule of Land et al. 2015, Problem 3, on a truncated ellipsoid (fibers/rule_ellipsoid.hpp).
#include "fibers/rule_ellipsoid.hpp"
#include "fibers/sources/register.hpp"

namespace poroheart {
namespace {

class EllipsoidSource : public FiberSource {
 public:
  EllipsoidSource(const Params& p, const ConfigNode* block) {
    r_.rs_endo = p["rs_endo"];
    r_.rs_epi = p["rs_epi"];
    r_.rl_endo = p["rl_endo"];
    r_.rl_epi = p["rl_epi"];
    r_.alpha_endo = p["alpha_endo"];
    r_.alpha_epi = p["alpha_epi"];
    if (block && (r_.rs_epi <= r_.rs_endo || r_.rl_epi <= r_.rl_endo))
      block->fail("the epicardial radii must exceed the endocardial ones");
  }
  FiberField build(const Mesh&, MPI_Comm) const override {
    FiberField field;
    field.location = FiberField::Location::Rule;
    field.rule = [r = r_](const Vec3& X) { return ellipsoid_frame(r, X); };
    field.source = "rule ellipsoid (Land et al. 2015, Problem 3)";
    return field;
  }

 private:
  EllipsoidRule r_;
};

}  // namespace

void register_ellipsoid_rule(Registry<FiberSource>& r) {
  const EllipsoidRule d;
  const Range angle = Range::closed(-180, 180);
  r.add<EllipsoidSource>("ellipsoid", "Land et al. 2015 Problem 3: helix angle linear across a truncated ellipsoid",
                         {{"rs_endo", "mm", d.rs_endo, Range::positive(), "short radius, endocardium"},
                          {"rs_epi", "mm", d.rs_epi, Range::positive(), "short radius, epicardium"},
                          {"rl_endo", "mm", d.rl_endo, Range::positive(), "long radius, endocardium"},
                          {"rl_epi", "mm", d.rl_epi, Range::positive(), "long radius, epicardium"},
                          {"alpha_endo", "deg", d.alpha_endo, angle, "helix angle, endocardium"},
                          {"alpha_epi", "deg", d.alpha_epi, angle, "helix angle, epicardium"}});
}

}  // namespace poroheart
