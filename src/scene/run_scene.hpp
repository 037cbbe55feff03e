#pragma once
// Runs a scene: builds the fields and stages it names (activation, electrophysiology, mechanics,
// output) and advances them with the time loop (time/time_loop.hpp); writes summary.json.
#include "scene/scene.hpp"
#include "time/run_summary.hpp"

namespace poroheart {

// Runs the scene; throws SolveError (after writing summary.json with status "solve_failed")
// when a step cannot be completed even after cutting it down to dt_min. A run stopped by a
// signal or the wall-time limit returns with status "interrupted" after writing a checkpoint.
// All ranks of comm run it together.
RunSummary run_scene(const Scene& scene, const RunOptions& options, MPI_Comm comm);

}  // namespace poroheart
