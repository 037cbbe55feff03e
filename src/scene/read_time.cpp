// The `time` block of a scene.
#include "scene/readers.hpp"

namespace poroheart {

TimeOptions read_time(const ConfigNode& time) {
  TimeOptions t;
  t.t_end = time.number("t_end", Range::positive());
  t.dt = time.number("dt", Range::positive());
  t.dt_initial = time.number("dt_initial", t.dt, Range::positive());
  if (t.dt_initial > t.dt) time.child("dt_initial").fail("dt_initial must not exceed dt");
  t.dt_min = time.number("dt_min", std::min(t.dt * 1e-4, t.dt_initial), Range::positive());
  t.cut_factor = time.number("cut_factor", 0.5, {0.0, 1.0, true, true});
  t.growth = time.number("growth", 1.5, Range::closed(1.0, 10.0));
  t.theta = time.number("theta", 1.0, {0.0, 1.0, true, false});
  if (t.dt > t.t_end) time.child("dt").fail("dt is larger than t_end");
  t.cell.method = cell_method_from_name(time.choice("cell_integrator", std::string("backward_euler"), cell_method_names()));
  t.cell.substeps = time.integer("cell_substeps", 1, Range::closed(1, 100000));
  t.cell.rtol = time.number("cell_rtol", 1e-6, Range::positive());
  t.cell.atol = time.number("cell_atol", 1e-8, Range::positive());
  return t;
}

}  // namespace poroheart
