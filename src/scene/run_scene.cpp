#include "scene/run_scene.hpp"

#include <chrono>
#include <memory>

#include "core/errors.hpp"
#include "mesh/topology.hpp"
#include "output/output_stage.hpp"
#include "scene/scene_stages.hpp"
#include "scene/summary.hpp"
#include "scene/unloading.hpp"
#include "time/activation_stage.hpp"
#include "time/mechanics_stage.hpp"
#include "time/monodomain_stage.hpp"
#include "time/run_stats.hpp"
#include "time/time_loop.hpp"

namespace poroheart {

RunSummary run_scene(const Scene& scene, const RunOptions& options, MPI_Comm comm) {
  const auto t_start = std::chrono::steady_clock::now();
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  RunSummary s;
  s.mpi_ranks = ranks;

  // The fields the scene names, and the stages that advance them (only those).
  Mesh mesh = scene.mesh;  // build_topology orients its facets outward
  const Topology topo = build_topology(mesh);
  // An imaged geometry under load: the run starts from its stress-free reference, with the
  // fibers pulled back to it.
  std::shared_ptr<const FiberField> fibers = scene.solid.fibers;
  if (scene.unloading) {
    s.unloading.emplace();
    try {
      fibers = unload(scene, mesh, topo, options, comm, *s.unloading);
    } catch (const SolveError& e) {
      s.status = "solve_failed";
      s.message = e.what();
    }
    if (!s.unloading->stopped.empty()) {
      s.status = "interrupted";
      s.message = "stopped during the unloading (" + s.unloading->stopped + ")";
    }
    if (s.status != "running") {
      if (rank == 0) {
        std::filesystem::create_directories(scene.output.directory);
        write_summary(scene.output.directory / "summary.json", scene, s,
                      std::vector<int>(scene.probes.size(), 1));  // no probe values yet
      }
      if (s.status == "solve_failed") throw SolveError(s.message);
      return s;
    }
  }
  SceneStages fields = build_scene_stages(scene, mesh, topo, comm, fibers);
  // Fields are written on the solid's mesh; electrophysiology alone writes the mesh it runs on.
  const Mesh& written = fields.problem ? mesh : fields.ep->mesh();
  if (fields.dofs) {
    s.dofs_total = fields.dofs->n_global;
    s.dofs_displacement = fields.dofs->n_u_global;
    s.dofs_pressure = fields.dofs->n_p_global;
    s.fields = {"displacement"};
    if (scene.solid.has_pressure()) s.fields.push_back(scene.solid.perfusion ? "pore_pressure" : "pressure");
    if (fields.circulation) s.fields.push_back("circulation_0d");
    if (fields.contact) s.fields.push_back("contact_pressure");
  }
  if (fields.ep) {
    s.dofs_potential = fields.ep->dofs().n_global;
    s.ep_cells = fields.ep->mesh().global_cells;
    s.ep_nodes = fields.ep->mesh().global_nodes;
    s.dofs_total += s.dofs_potential;
    s.fields.push_back("potential");
  }
  std::unique_ptr<AnalyticSolution> analytic;
  if (scene.verification) analytic = make_analytic_solution(*scene.verification);

  // A restart continues from the newest checkpoint of options.restart: its time cuts probes.csv
  // and the .pvd index back before they are continued.
  std::unique_ptr<CheckpointFile> restart;
  double resume_at = -1.0;
  if (!options.restart.empty()) {
    const auto file = latest_checkpoint(options.restart);
    if (file.empty()) throw InputError(options.restart.string() + ": no checkpoint_<step>.h5 to restart from");
    restart = std::make_unique<CheckpointFile>(file, CheckpointFile::Mode::Read, comm);
    resume_at = restart->read_scalar("t");
  }
  OutputStage output(scene.name, scene.output, scene.probes,
                     {comm, &written, fields.problem.get(), fields.mechanics.get(), fields.activation.get(), fields.ep.get(),
                      analytic.get(), fields.tying.get(), fields.contact.get()},
                     resume_at);

  // Operator splitting, in this order: activation, electrophysiology, mechanics; then the output.
  std::vector<Stage*> stages = fields.in_order();
  stages.push_back(&output);
  for (const Stage* stage : stages) s.stages.push_back(stage->name());

  TimeLoop loop(comm, scene.time, {scene.output.directory, scene.checkpoint_every, scene.output.every},
                stages);
  if (restart) {
    loop.resume(*restart, s);
    restart.reset();
  }
  loop.run(options, s);
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  s.peak_rss_mb = peak_rss_mb(comm);
  const DofLayout& layout = fields.dofs ? *fields.dofs : fields.ep->dofs();
  s.partition = {on_each_rank(static_cast<double>(layout.my_cells.size()), comm),
                 on_each_rank(static_cast<double>(written.cells.size()), comm),
                 on_each_rank(static_cast<double>(written.X.size()), comm),
                 on_each_rank(static_cast<double>(layout.n_owned), comm),
                 on_each_rank(static_cast<double>(layout.ghosts.size()), comm), on_each_rank(own_peak_rss_mb(), comm),
                 on_each_rank(mesh_megabytes(written), comm),
                 on_each_rank(fields.newton ? fields.newton->jacobian_megabytes() : 0.0, comm)};
  s.cpu_time_s = cpu_seconds(comm);
  if (rank == 0) write_summary(scene.output.directory / "summary.json", scene, s, output.probe_widths());
  if (s.status == "solve_failed") throw SolveError(s.message);
  return s;
}

}  // namespace poroheart
