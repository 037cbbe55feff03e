// The `checkpoint` block of a scene: how often, and when to stop before a wall-time limit.
#include "core/duration.hpp"
#include "scene/readers.hpp"

namespace poroheart {
namespace {

// A wall-clock duration key (core/duration.hpp), in seconds.
double duration_seconds(const ConfigNode& node) {
  const auto seconds = parse_duration(node.as_string());
  if (!seconds) node.fail("expected " + std::string(kDurationForms) + ", not '" + node.as_string() + "'");
  return *seconds;
}

}  // namespace

void read_checkpoint(const ConfigNode& node, Scene& scene) {
  if (node.has("every")) scene.checkpoint_every = node.child("every").as_int(Range::closed(1, 1e9));
  if (node.has("max_wall_time")) scene.max_wall_time_s = duration_seconds(node.child("max_wall_time"));
  if (node.has("stop_grace")) scene.newton.stop_grace = duration_seconds(node.child("stop_grace"));
}

}  // namespace poroheart
