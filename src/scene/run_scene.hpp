#pragma once
// Advances a scene in time: for each step, Newton on the solid at t_{n+1} (quasi-static,
// loads and prescribed displacements scaled by their time functions); a failed step is cut
// and retried; accepted steps record probes and, every N steps, the VTU/PVD output.
#include "scene/scene.hpp"
#include "time/run_summary.hpp"

namespace poroheart {

// Runs the scene; throws SolveError (after writing summary.json with status "solve_failed")
// when a step cannot be completed even after cutting it down to dt_min. A run stopped by a
// signal or the wall-time limit returns with status "interrupted" after writing a checkpoint.
RunSummary run_scene(const Scene& scene, const RunOptions& options);

// A scene without mechanics: monodomain electrophysiology alone (called by run_scene).
RunSummary run_electrophysiology(const Scene& scene, const RunOptions& options);

}  // namespace poroheart
