#pragma once
#include "ode/cell_integrators.hpp"

namespace poroheart {

struct TimeOptions {
  double t_end = 1.0;
  double dt = 1.0;          // the largest step
  double dt_initial = 1.0;  // the first step; later ones grow by `growth` after easy steps, up to dt
  double theta = 1.0;       // one-step-theta: 1 backward Euler, 0.5 trapezoidal (inertia only)
  double dt_min = 1e-6;     // smallest step after cuts (s)
  double cut_factor = 0.5;  // dt multiplier after a failed step
  double growth = 1.5;      // dt multiplier after an easy step, up to dt
  int easy_iterations = 4;  // a step that took at most this many Newton iterations is easy
  CellIntegratorOptions cell;  // activation ODEs: method, substeps per time step, tolerances
};

}  // namespace poroheart
