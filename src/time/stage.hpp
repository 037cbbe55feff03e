#pragma once
// A stage of the time loop: one part of a step (an activation model, the monodomain, the solid
// with Darcy flow, the output), advanced over [t, t + dt] from its committed state. The loop
// (time/time_loop.hpp) advances every stage in order; if one fails, all restore their
// committed state and the step is retried shorter; if all succeed, they accept and commit.
#include <string>

#include "io/checkpoint.hpp"
#include "time/run_summary.hpp"

namespace poroheart {

// What a stage's advance did.
struct StageStep {
  bool converged = true;   // false: the step is cut and retried
  bool abandoned = false;  // a stop signal ended its solve: the step is undone and the run stops
  int iterations = 0;      // Newton iterations (0: no nonlinear solve); few let dt grow
  int linear_iterations = 0;
  std::string reason;      // why it did not converge
  std::string failure;     // what the error message adds when cutting cannot help
  std::string detail;      // for the progress line ("newton 3  |R| = 1.2e-08")
};

// An accepted step, as the stages see it before they commit.
struct AcceptedStep {
  int step = 0;      // 0: the initial state
  double t = 0.0;
  double dt = 0.0;   // its size (0 at step 0)
  bool write_fields = true;  // an output step
};

class Stage {
 public:
  virtual ~Stage() = default;
  // The name summary.json and `poroheart check` list (scene/stage_names).
  virtual std::string name() const = 0;
  // The trial state at t + dt from the committed one at t.
  virtual StageStep advance(double t, double dt) = 0;
  // Every stage advanced: seen before any commit (the output records the trial state, whose
  // rates still need the committed history).
  virtual void accept(const AcceptedStep&) {}
  virtual void commit() {}
  // Back to the committed state (a step that failed or was abandoned).
  virtual void restore() {}
  // The committed state a restart needs, in one list for checkpoint and restart.
  virtual void state(CheckpointState&) {}
  // Its counters and timers in the run summary.
  virtual void report(RunSummary&) const {}
};

}  // namespace poroheart
