#pragma once
// The built-in fiber sources: one file each in fibers/sources/, one register_* function each.
#include "fibers/fiber_source.hpp"

namespace poroheart {

void register_vtu_vectors(Registry<FiberSource>& r);
void register_lon_vectors(Registry<FiberSource>& r);
void register_dti_image(Registry<FiberSource>& r);
void register_ellipsoid_rule(Registry<FiberSource>& r);
void register_ldrb_rule(Registry<FiberSource>& r);

}  // namespace poroheart
