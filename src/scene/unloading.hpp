#pragma once
// The unloaded reference: the stress-free geometry X whose inflation under the scene's loads
// reproduces the imaged (loaded) geometry x_img at t = load_time. The fixed point of Sellier 2011
// (J. Fluids Struct. 27:1461, "An iterative method for the inverse elasto-static problem"), the
// backward displacement method of Bols et al. 2013 (J. Comput. Appl. Math. 246:10):
//   X_0 = x_img,   r_k = X_k + u(X_k) - x_img,   X_{k+1} = X_k - w_k r_k,
// u(X_k) the scene's displacement at load_time from the reference X_k (a run of all its stages
// but the output, from t = 0: what the run itself does up to load_time, a resting tension of the
// cells included). w_k = 1 is Sellier's update; with Aitken's
// relaxation (Irons and Tuck 1969; Kuttler and Wall 2008, Comput. Mech. 43:61; for unloading,
// Rausch et al. 2017, J. Biomech. 58:227)
//   w_k = -w_{k-1} r_{k-1} . (r_k - r_{k-1}) / |r_k - r_{k-1}|^2.
// It stops when max_nodes |r_k| <= tolerance: X_k is the unloaded reference. The scene's fibers
// are those seen in the imaged geometry: each inflation from X_k uses them pulled back to X_k by
// F = Grad_{X_k} x_img (fibers/pull_back.hpp), so that the converged reference carries the
// fibres that its inflation turns into the imaged ones.
#include <mpi.h>

#include <memory>

#include "scene/scene.hpp"
#include "time/run_summary.hpp"

namespace poroheart {

// Collective over comm. On entry mesh (this rank's part, build_topology done, topo its topology)
// holds the imaged geometry; on exit mesh.X is the unloaded reference. SolveError (exit 3) when
// an inflation fails or the iteration does not reach the tolerance in max_iterations; report
// holds the iterations done either way. A stop (signal, run.max_wall_time_s) ends it with
// report.stopped set and no checkpoint. Unless run.quiet, rank 0 prints a line per iteration.
// Returns the fibers on the unloaded reference (scene.solid.fibers pulled back; null without).
std::shared_ptr<const FiberField> unload(const Scene& scene, Mesh& mesh, const Topology& topo, const RunOptions& run,
                                         MPI_Comm comm, UnloadingReport& report);

}  // namespace poroheart
