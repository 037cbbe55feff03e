#include "scene/run_scene.hpp"

#include <chrono>
#include <memory>

#include "core/errors.hpp"
#include "mesh/topology.hpp"
#include "output/output_stage.hpp"
#include "scene/summary.hpp"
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
  std::unique_ptr<DofLayout> dofs;
  std::unique_ptr<SolidProblem> problem;
  std::unique_ptr<CirculationProblem> circulation;
  std::unique_ptr<TiedProblem> tying;
  std::unique_ptr<ContactProblem> contact;
  std::unique_ptr<NewtonSolver> newton;
  std::unique_ptr<ActivationStage> activation;
  std::unique_ptr<MechanicsStage> mechanics;
  if (scene.mechanics) {
    const int globals = scene.circulation ? static_cast<int>(scene.circulation->model->states().size())
                        : scene.contact   ? static_cast<int>(contact_slave_nodes(mesh, scene.contact->slave_tag, comm))
                                          : 0;
    dofs = std::make_unique<DofLayout>(build_dof_layout(mesh, topo, scene.solid.has_pressure(), comm, globals,
                                                       pressure_cells(mesh, scene.materials, scene.solid)));
    problem = std::make_unique<SolidProblem>(mesh, topo, *dofs, scene.materials, scene.bcs, scene.solid);
    if (scene.circulation)
      circulation =
          std::make_unique<CirculationProblem>(*problem, scene.circulation->model, scene.circulation->cavities,
                                               scene.circulation->preload);
    if (!scene.interfaces.empty()) tying = std::make_unique<TiedProblem>(*problem, scene.interfaces);
    if (scene.contact) contact = std::make_unique<ContactProblem>(*problem, *scene.contact);
    NonlinearProblem& solved = circulation ? static_cast<NonlinearProblem&>(*circulation)
                               : tying     ? static_cast<NonlinearProblem&>(*tying)
                               : contact   ? static_cast<NonlinearProblem&>(*contact)
                                           : *problem;
    newton = std::make_unique<NewtonSolver>(solved, scene.newton, scene.linear);
    activation = std::make_unique<ActivationStage>(*problem, scene.time.cell);
    mechanics = std::make_unique<MechanicsStage>(*problem, *newton, scene.time.theta, circulation.get(), tying.get(),
                                                 contact.get());
    s.dofs_total = dofs->n_global;
    s.dofs_displacement = dofs->n_u_global;
    s.dofs_pressure = dofs->n_p_global;
    s.fields = {"displacement"};
    if (scene.solid.has_pressure()) s.fields.push_back(scene.solid.perfusion ? "pore_pressure" : "pressure");
    if (circulation) s.fields.push_back("circulation_0d");
    if (contact) s.fields.push_back("contact_pressure");
  }
  std::unique_ptr<Monodomain> ep;
  std::unique_ptr<MonodomainStage> electrophysiology;
  if (scene.electrophysiology) {
    ep = std::make_unique<Monodomain>(mesh, *scene.electrophysiology, comm);
    electrophysiology = std::make_unique<MonodomainStage>(*ep, problem.get());
    s.dofs_potential = ep->dofs().n_global;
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
                     {comm, &mesh, problem.get(), mechanics.get(), activation.get(), ep.get(), analytic.get(), tying.get(), contact.get()},
                     resume_at);

  // Operator splitting, in this order: activation, electrophysiology, mechanics; then the output.
  std::vector<Stage*> stages;
  if (activation && !activation->empty()) stages.push_back(activation.get());
  if (electrophysiology) stages.push_back(electrophysiology.get());
  if (mechanics) stages.push_back(mechanics.get());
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
  const DofLayout& layout = dofs ? *dofs : ep->dofs();
  s.partition = {on_each_rank(static_cast<double>(layout.my_cells.size()), comm),
                 on_each_rank(static_cast<double>(mesh.cells.size()), comm),
                 on_each_rank(static_cast<double>(mesh.X.size()), comm),
                 on_each_rank(static_cast<double>(layout.n_owned), comm),
                 on_each_rank(static_cast<double>(layout.ghosts.size()), comm), on_each_rank(own_peak_rss_mb(), comm),
                 on_each_rank(mesh_megabytes(mesh), comm),
                 on_each_rank(newton ? newton->jacobian_megabytes() : 0.0, comm)};
  s.cpu_time_s = cpu_seconds(comm);
  if (rank == 0) write_summary(scene.output.directory / "summary.json", scene, s, output.probe_widths());
  if (s.status == "solve_failed") throw SolveError(s.message);
  return s;
}

}  // namespace poroheart
