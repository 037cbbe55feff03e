// A scene with electrophysiology and no mechanics (e.g. the Niederer et al. 2011 slab): the
// monodomain advanced step by step, its probes (potential, activation time at points) every
// step, the potential / activation-time fields every `output.every` steps, summary.json at the end.

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/collectively.hpp"
#include "core/errors.hpp"
#include "io/checkpoint.hpp"
#include "output/field_output.hpp"
#include "output/probes.hpp"
#include "scene/summary.hpp"
#include "mesh/topology.hpp"
#include "time/progress.hpp"
#include "time/run_stats.hpp"
#include "time/stop_control.hpp"
#include "scene/run_scene.hpp"

namespace poroheart {

RunSummary run_electrophysiology(const Scene& scene, const RunOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count(); };
  int rank = 0, ranks = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &ranks);

  Mesh mesh = scene.mesh;
  const Topology topo = build_topology(mesh);
  Monodomain ep(mesh, topo, *scene.electrophysiology);
  std::vector<int> tracked;
  for (const auto& p : scene.probes) tracked.push_back(ep.track_point(p.point));

  RunSummary s;
  s.mpi_ranks = ranks;
  s.dofs_total = s.dofs_potential = ep.dofs().n_global;
  s.fields = {"potential"};
  s.stages = stage_names(scene);
  std::vector<int> widths(scene.probes.size(), 1);
  for (const auto& p : scene.probes) s.probe_columns.push_back(p.name);

  std::error_code ec;
  if (rank == 0) std::filesystem::create_directories(scene.output.directory, ec);
  MPI_Barrier(PETSC_COMM_WORLD);
  std::unique_ptr<CheckpointFile> restart;
  double resume_at = -1.0;
  if (!options.restart.empty()) {
    const auto file = latest_checkpoint(options.restart);
    if (file.empty()) throw InputError(options.restart.string() + ": no checkpoint_<step>.h5 to restart from");
    restart = std::make_unique<CheckpointFile>(file, CheckpointFile::Mode::Read);
    resume_at = restart->read_scalar("t");
  }
  std::unique_ptr<ProbeCsv> csv;
  if (rank == 0 && !scene.probes.empty())
    csv = restart ? std::make_unique<ProbeCsv>(scene.output.directory / "probes.csv", s.probe_columns, resume_at)
                  : std::make_unique<ProbeCsv>(scene.output.directory / "probes.csv", s.probe_columns);
  std::unique_ptr<FieldOutput> fields;
  if (scene.output.vtu) fields = std::make_unique<FieldOutput>(scene.name, scene.mesh, scene.output, nullptr, &ep, resume_at);

  double t = 0.0;
  int step = 0;
  auto write_checkpoint = [&] {
    const auto path = checkpoint_path(scene.output.directory, step);
    CheckpointFile f(path, CheckpointFile::Mode::Write);
    f.write("t", t);
    f.write("step", static_cast<double>(step));
    ep.write_checkpoint(f);
    f.commit();
    prune_checkpoints(scene.output.directory, 2);  // this one and the one before
    return path;
  };
  auto record = [&](bool write_fields) {
    const auto t0 = std::chrono::steady_clock::now();
    s.probe_values.clear();
    for (std::size_t i = 0; i < scene.probes.size(); ++i)
      s.probe_values.push_back(scene.probes[i].kind == ProbeKind::ActivationTime ? ep.point_activation_time(tracked[i])
                                                                                : ep.point_potential(tracked[i]));
    collectively([&] {  // a full disk on rank 0 stops every rank
      if (csv) csv->add(t, s.probe_values);
    });
    if (fields && write_fields) fields->write(step, t, nullptr);
    s.output_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  auto finish = [&](const std::string& status, const std::string& message) {
    s.status = status;
    s.message = message;
    s.t_final = t;
    s.steps = step;
    s.cell_stage_s = ep.cell_stage_seconds();
    s.ep_diffusion_s = ep.diffusion_seconds();
    s.ep_linear_iterations = ep.linear_iterations();
    s.wall_time_s = elapsed();
    s.peak_rss_mb = peak_rss_mb();
    s.cpu_time_s = cpu_seconds();
    if (rank == 0) write_summary(scene.output.directory / "summary.json", scene, s, scene.probes, widths);
  };
  if (restart) {
    t = restart->read_scalar("t");
    step = static_cast<int>(restart->read_scalar("step"));
    ep.read_checkpoint(*restart);
    restart.reset();
  } else {
    record(true);
  }

  const double dt = scene.time.dt, t_end = scene.time.t_end;
  const int planned = static_cast<int>(std::ceil(t_end / dt - 1e-9));
  StopControl stop(PETSC_COMM_WORLD, options.max_wall_time_s, options.started);
  Progress progress(options.quiet, rank, planned, t, t_end);
  std::string stop_reason;
  auto step_start = std::chrono::steady_clock::now();
  while (t < t_end - 1e-12 * t_end) {
    if (stop_reason = stop.reason(); !stop_reason.empty()) break;
    const double h = std::min(dt, t_end - t);
    try {
      ep.advance(t, h);
    } catch (const SolveError& e) {
      finish("solve_failed", e.what());
      throw;
    }
    t += h;
    if (t_end - t < 1e-12 * t_end) t = t_end;
    ++step;
    record(step % scene.output.every == 0 || step == planned);
    ep.commit();
    if (scene.checkpoint_every > 0 && step % scene.checkpoint_every == 0) {
      const double t0 = elapsed();
      write_checkpoint();
      stop.checkpoint_written(elapsed() - t0);
    }
    const auto now = std::chrono::steady_clock::now();
    stop.step_taken(std::chrono::duration<double>(now - step_start).count());
    step_start = now;
    progress.step(step, t);
  }
  progress.finish();
  if (!stop_reason.empty()) {
    s.checkpoint = write_checkpoint();
    finish("interrupted", stop_reason);
    return s;
  }
  finish("success", "");
  return s;
}

}  // namespace poroheart
