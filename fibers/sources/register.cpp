// The built-in fiber sources: one line each.
#include "fibers/sources/register.hpp"

namespace poroheart {

void register_fiber_sources(Registry<FiberSource>& r) {
  register_vtu_vectors(r);
  register_lon_vectors(r);
  register_dti_image(r);
  register_ellipsoid_rule(r);
  register_ldrb_rule(r);
}

}  // namespace poroheart
