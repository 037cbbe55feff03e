#include "scene/unloading.hpp"

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "fibers/pull_back.hpp"
#include "mesh/node_exchange.hpp"
#include "output/solid_fields.hpp"
#include "scene/scene_stages.hpp"
#include "time/time_loop.hpp"

namespace poroheart {
namespace {

// The displacement at every node of this rank's part (3 per node) at load_time, inflating the
// reference mesh.X with the scene's stages (all but the output).
// Empty when a stop (signal, wall-time limit) ended the inflation; `stopped` then says why.
std::vector<double> inflate(const Scene& scene, const Mesh& mesh, const Topology& topo, const NodeExchange& nodes,
                            std::shared_ptr<const FiberField> fibers, double load_time, int iteration,
                            const RunOptions& stop, MPI_Comm comm, std::string& stopped) {
  SceneStages fields = build_scene_stages(scene, mesh, topo, comm, std::move(fibers));
  TimeOptions time = scene.time;
  time.t_end = load_time;
  time.dt = std::min(time.dt, load_time);
  time.dt_initial = std::min(time.dt_initial, time.dt);
  TimeLoop loop(comm, time, {scene.output.directory, 0, 1, false}, fields.in_order());
  RunOptions options = stop;
  options.quiet = true;
  options.restart.clear();
  RunSummary run;
  loop.run(options, run);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (run.status == "interrupted") {  // no checkpoint: an inflation's state is nothing to continue from
    stopped = run.message;
    return {};
  }
  if (run.status != "success") {
    std::ostringstream msg;
    msg << "unloading: the inflation of iteration " << iteration << " did not reach t = " << load_time << ": "
        << run.message;
    throw SolveError(msg.str());
  }
  std::vector<std::int64_t> owned;
  for (std::size_t n = 0; n < mesh.X.size(); ++n)
    if (mesh.node_owner[n] == rank) owned.push_back(static_cast<std::int64_t>(n));
  std::vector<double> u_owned, p;
  node_fields(*fields.problem, fields.mechanics->displacement(), owned, u_owned, p);
  std::vector<double> u(3 * mesh.X.size(), 0.0);
  for (std::size_t i = 0; i < owned.size(); ++i)
    for (int k = 0; k < 3; ++k) u[3 * owned[i] + k] = u_owned[3 * i + k];
  nodes.to_copies(u, 3);
  return u;
}

// The largest angle (degrees) between the fibres of two fields on this rank's part (collective).
double largest_rotation(const FiberField& a, const FiberField& b, MPI_Comm comm) {
  double cos_min = 1.0;
  for (std::size_t i = 0; i < a.frames.size(); ++i)
    cos_min = std::min(cos_min, std::abs(a.frames[i].f.dot(b.frames[i].f)));
  double global = 1.0;
  MPI_Allreduce(&cos_min, &global, 1, MPI_DOUBLE, MPI_MIN, comm);
  return std::acos(std::min(1.0, global)) * 180.0 / std::numbers::pi;
}

}  // namespace

std::shared_ptr<const FiberField> unload(const Scene& scene, Mesh& mesh, const Topology& topo, const RunOptions& run,
                                         MPI_Comm comm, UnloadingReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  const UnloadingOptions& options = *scene.unloading;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const NodeExchange nodes(mesh, comm);
  const std::vector<Eigen::Vector3d> imaged = mesh.X;
  const std::size_t n_nodes = mesh.X.size();
  // Dot products over the owned nodes (each node once over the ranks).
  auto owned_dot = [&](const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
    double local = 0.0;
    for (std::size_t n = 0; n < n_nodes; ++n)
      if (mesh.node_owner[n] == rank) local += a[n].dot(b[n]);
    double global = 0.0;
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, comm);
    return global;
  };
  std::vector<Eigen::Vector3d> r(n_nodes), r_previous, difference(n_nodes);
  double w = 1.0;
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const auto& imaged_fibers = scene.solid.fibers;
  const bool pull_back = imaged_fibers && imaged_fibers->location != FiberField::Location::Rule;
  std::shared_ptr<const FiberField> fibers = imaged_fibers;
  for (int k = 0;; ++k) {  // ends at the tolerance, or throws after max_iterations
    if (pull_back && k > 0) {
      fibers = std::make_shared<const FiberField>(pulled_back_fibers(*imaged_fibers, mesh, imaged, nodes));
      report.fiber_rotation_deg = largest_rotation(*fibers, *imaged_fibers, comm);
    }
    const std::vector<double> u = inflate(scene, mesh, topo, nodes, fibers, options.load_time, k, run, comm, report.stopped);
    report.wall_time_s = elapsed();
    if (!report.stopped.empty()) return nullptr;
    double local_max = 0.0;
    for (std::size_t n = 0; n < n_nodes; ++n) {
      r[n] = mesh.X[n] + Eigen::Vector3d(u[3 * n], u[3 * n + 1], u[3 * n + 2]) - imaged[n];
      if (mesh.node_owner[n] == rank) local_max = std::max(local_max, r[n].norm());
    }
    double distance = 0.0;
    MPI_Allreduce(&local_max, &distance, 1, MPI_DOUBLE, MPI_MAX, comm);
    report.distances_mm.push_back(distance);
    if (!run.quiet && rank == 0)
      std::cout << "unloading: iteration " << k << ": inflated geometry " << distance << " mm from the imaged one ("
                << report.wall_time_s << " s)" << std::endl;
    if (!std::isfinite(distance)) throw SolveError("unloading: iteration " + std::to_string(k) + " gave NaN");
    if (distance <= options.tolerance) return fibers;
    if (k == options.max_iterations) {
      std::ostringstream msg;
      msg << "unloading did not converge: after " << k << " iterations the inflated geometry is still "
          << distance << " mm from the imaged one (unloading.tolerance " << options.tolerance
          << " mm; the distances fell " << report.distances_mm.front() << " -> " << distance
          << " mm). Raise unloading.max_iterations, or check that the loads at unloading.load_time are the imaged "
             "state's";
      throw SolveError(msg.str());
    }
    if (options.aitken && !r_previous.empty()) {
      for (std::size_t n = 0; n < n_nodes; ++n) difference[n] = r[n] - r_previous[n];
      const double dd = owned_dot(difference, difference);
      if (dd > 0.0) w = -w * owned_dot(r_previous, difference) / dd;
    }
    report.relaxation.push_back(w);
    for (std::size_t n = 0; n < n_nodes; ++n) mesh.X[n] -= w * r[n];
    r_previous = r;
  }
}

}  // namespace poroheart
