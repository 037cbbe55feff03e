#include "scene/run_scene.hpp"

#include "time/run_stats.hpp"

#include <petscvec.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/collectively.hpp"
#include "core/errors.hpp"
#include "core/petsc_error.hpp"
#include "fem/dof_layout.hpp"
#include "io/checkpoint.hpp"
#include "output/field_output.hpp"
#include "output/probes.hpp"
#include "scene/summary.hpp"
#include "mesh/topology.hpp"
#include "solve/newton.hpp"
#include "time/progress.hpp"
#include "time/region_activation.hpp"
#include "time/stop_control.hpp"
#include "verification/analytic.hpp"

namespace poroheart {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

// Copies a distributed vector to a std::vector on rank 0 (empty elsewhere).
class Gather {
 public:
  explicit Gather(Vec v) { PH_PETSC(VecScatterCreateToZero(v, &scatter_, &full_)); }
  ~Gather() {
    VecScatterDestroy(&scatter_);
    VecDestroy(&full_);
  }
  std::vector<double> operator()(Vec v, int rank) {
    PH_PETSC(VecScatterBegin(scatter_, v, full_, INSERT_VALUES, SCATTER_FORWARD));
    PH_PETSC(VecScatterEnd(scatter_, v, full_, INSERT_VALUES, SCATTER_FORWARD));
    if (rank != 0) return {};
    PetscInt n;
    const PetscScalar* a;
    PH_PETSC(VecGetSize(full_, &n));
    PH_PETSC(VecGetArrayRead(full_, &a));
    std::vector<double> out(a, a + n);
    PH_PETSC(VecRestoreArrayRead(full_, &a));
    return out;
  }

 private:
  VecScatter scatter_ = nullptr;
  Vec full_ = nullptr;
};

bool all_finite(Vec v) {
  PetscReal norm;
  VecNorm(v, NORM_INFINITY, &norm);
  return std::isfinite(norm);
}

}  // namespace

RunSummary run_scene(const Scene& scene, const RunOptions& options) {
  if (!scene.mechanics) return run_electrophysiology(scene, options);
  const auto t_start = Clock::now();
  int rank = 0, ranks = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &ranks);

  Mesh mesh = scene.mesh;
  const Topology topo = build_topology(mesh);
  const DofLayout dofs = build_dof_layout(mesh, topo, scene.solid.has_pressure(), rank, ranks);
  SolidProblem problem(mesh, topo, dofs, scene.materials, scene.bcs, scene.solid);
  NewtonSolver newton(problem, mesh, scene.newton, scene.linear);

  RunSummary s;
  s.mpi_ranks = ranks;
  s.dofs_total = dofs.n_global;
  s.dofs_displacement = dofs.n_u_global;
  s.dofs_pressure = dofs.n_p_global;
  s.fields = {"displacement"};
  if (scene.solid.has_pressure()) s.fields.push_back(scene.solid.perfusion ? "pore_pressure" : "pressure");
  s.stages = stage_names(scene);
  // Electrophysiology (staggered): the monodomain over [t, t + dt] before each mechanics step,
  // its tension per cell handed to the solid. The coupling is one-way (tension from the reference
  // potential; no stretch feedback), so it stays stable as dt shrinks.
  std::unique_ptr<Monodomain> ep;
  std::vector<int> tracked(scene.probes.size(), -1);
  if (scene.electrophysiology) {
    ep = std::make_unique<Monodomain>(mesh, topo, *scene.electrophysiology);
    for (std::size_t i = 0; i < scene.probes.size(); ++i)
      if (scene.probes[i].kind == ProbeKind::ActivationTime || scene.probes[i].kind == ProbeKind::Potential)
        tracked[i] = ep->track_point(scene.probes[i].point);
    s.dofs_potential = ep->dofs().n_global;
    s.dofs_total += s.dofs_potential;
    s.fields.push_back("potential");
  }
  // Activation: each region's cell model (uniform over the region without electrophysiology,
  // unless the model varies in space), time/region_activation.hpp.
  std::vector<RegionActivation> activations;
  for (const auto& m : problem.materials())
    if (m.activation) activations.emplace_back(m, problem, scene.time.cell);
  std::unique_ptr<AnalyticSolution> analytic;
  if (scene.verification) analytic = make_analytic_solution(*scene.verification);
  double error2 = 0.0, reference2 = 0.0;  // space-time integrals of the pressure error

  std::error_code ec;
  if (rank == 0) std::filesystem::create_directories(scene.output.directory, ec);
  MPI_Barrier(PETSC_COMM_WORLD);

  // Probes and files live on rank 0, which sees the gathered solution.
  std::unique_ptr<Probes> probes;
  // A restart continues from the newest checkpoint of options.restart: its time cuts probes.csv
  // and the .pvd index back before they are continued.
  std::unique_ptr<CheckpointFile> restart;
  double resume_at = -1.0;
  if (!options.restart.empty()) {
    const auto file = latest_checkpoint(options.restart);
    if (file.empty()) throw InputError(options.restart.string() + ": no checkpoint_<step>.h5 to restart from");
    restart = std::make_unique<CheckpointFile>(file, CheckpointFile::Mode::Read);
    resume_at = restart->read_scalar("t");
  }
  std::unique_ptr<ProbeCsv> csv;
  std::unique_ptr<FieldOutput> fields;
  collectively([&] {
    if (rank != 0) return;
    probes = std::make_unique<Probes>(mesh, problem, scene.probes);
    s.probe_columns = probes->columns();
    if (!scene.probes.empty())
      csv = restart ? std::make_unique<ProbeCsv>(scene.output.directory / "probes.csv", s.probe_columns, resume_at)
                    : std::make_unique<ProbeCsv>(scene.output.directory / "probes.csv", s.probe_columns);
  });
  if (scene.output.vtu) fields = std::make_unique<FieldOutput>(scene.name, scene.mesh, scene.output, &problem, ep.get(), resume_at);
  bool needs_reactions = rank == 0 && probes->needs_reactions();
  {
    int nr = needs_reactions;
    MPI_Bcast(&nr, 1, MPI_INT, 0, PETSC_COMM_WORLD);
    needs_reactions = nr;
  }

  Vec U = problem.create_vector(), U_prev = problem.create_vector(), R_raw = problem.create_vector();
  PH_PETSC(VecZeroEntries(U));
  // Inertia (one-step-theta, endpoint form, DESIGN.md): with u_n, v_n, a_n of the last step,
  //   v = (u - u_n)/(theta dt) - (1-theta)/theta v_n,   a = (v - v_n)/(theta dt) - (1-theta)/theta a_n
  //     = shift u + a_hist,  shift = 1/(theta dt)^2,
  //   a_hist = -shift u_n - v_n/(theta^2 dt) - (1-theta)/theta a_n.
  // Starts from rest (v_0 = 0) with a_0 in equilibrium with the loads at t = 0.
  Vec V = nullptr, A = nullptr, A_hist = nullptr;
  if (scene.solid.inertia) {
    V = problem.create_vector();
    A = problem.create_vector();
    A_hist = problem.create_vector();
    PH_PETSC(VecZeroEntries(V));
    PH_PETSC(VecZeroEntries(A));
    PH_PETSC(VecZeroEntries(A_hist));
    problem.apply_dirichlet(U, 0.0);
    problem.initial_acceleration(U, 0.0, A);
  }
  const double theta = scene.time.theta;
  Vec U_older = scene.solid.inertia ? nullptr : problem.create_vector();  // u_{n-1}, for the predictor
  double dt_last = 0.0;
  Gather gather(U);
  std::vector<int> widths;
  if (rank == 0)
    for (std::size_t i = 0; i < scene.probes.size(); ++i) widths.push_back(probes->width(i));

  auto record = [&](int step, double t, bool write_fields) {
    const auto t0 = Clock::now();
    if (!scene.probes.empty()) {  // probes see the whole solution on rank 0
      std::vector<double> collective(scene.probes.size(), 0.0);
      for (std::size_t i = 0; i < scene.probes.size(); ++i) {
        if (scene.probes[i].kind == ProbeKind::FluidMass)
          collective[i] = scene.solid.perfusion->density * problem.fluid_volume(U);
        if (scene.probes[i].kind == ProbeKind::StrainEnergy) collective[i] = problem.strain_energy(U, t);
        if (scene.probes[i].kind == ProbeKind::KineticEnergy) collective[i] = problem.kinetic_energy(V);
        if (scene.probes[i].kind == ProbeKind::FluidOutflow)
          collective[i] = problem.prescribed_inflow(scene.probes[i].tag, t);
        if (scene.probes[i].kind == ProbeKind::ActiveTension)
          for (const auto& a : activations)
            if (a.material().tag == scene.probes[i].tag) collective[i] = a.tension();
        if (scene.probes[i].kind == ProbeKind::ActivationTime) collective[i] = ep->point_activation_time(tracked[i]);
        if (scene.probes[i].kind == ProbeKind::Potential) collective[i] = ep->point_potential(tracked[i]);
      }
      const std::vector<double> full = gather(U, rank);
      std::vector<double> raw;
      if (needs_reactions) {
        problem.residual(U, t, R_raw, true);
        raw = gather(R_raw, rank);
      }
      collectively([&] {  // a full disk on rank 0 stops every rank
        if (rank != 0) return;
        s.probe_values = probes->evaluate(full, raw, collective, step > 0 ? dt_last : 0.0);
        csv->add(t, s.probe_values);
      });
    }
    if (fields && write_fields) fields->write(step, t, U);  // every rank writes its cells
    s.output_s += seconds(t0);
  };

  const TimeOptions& to = scene.time;
  const int planned = static_cast<int>(std::ceil(to.t_end / to.dt - 1e-9));
  double t = 0.0, dt = to.dt_initial;
  int step = 0;
  // Checkpoint (after a commit): everything the next step reads, so that a restart continues
  // exactly as the uninterrupted run would.
  auto activation_key = [](std::size_t region) { return "activation_" + std::to_string(region) + "_"; };
  // A stop checkpoint also keeps modified Newton's Jacobian, so that the continued run takes the
  // iterations the uninterrupted one takes; after a periodic one, both assemble a fresh Jacobian.
  auto write_checkpoint = [&](bool at_stop) {
    const auto path = checkpoint_path(scene.output.directory, step);
    CheckpointFile f(path, CheckpointFile::Mode::Write);
    f.write("t", t);
    f.write("step", static_cast<double>(step));
    f.write("dt", dt);
    f.write("dt_last", dt_last);
    f.write("U", U);
    if (U_older) f.write("U_older", U_older);
    if (V) {
      f.write("V", V);
      f.write("A", A);
    }
    f.write("solid_history", problem.history());
    for (std::size_t i = 0; i < activations.size(); ++i) activations[i].write(f, activation_key(i));
    if (ep) ep->write_checkpoint(f);
    f.write("error2", error2);
    f.write("reference2", reference2);
    f.write("newton_iterations", static_cast<double>(s.newton_iterations));
    f.write("linear_iterations", static_cast<double>(s.linear_iterations));
    f.write("step_cuts", static_cast<double>(s.step_cuts));
    if (at_stop) newton.write_kept_jacobian(f);
    f.commit();
    if (!at_stop) newton.forget_jacobian();
    prune_checkpoints(scene.output.directory, 2);  // this one and the one before it
    return path;
  };
  if (restart) {
    CheckpointFile& f = *restart;
    t = f.read_scalar("t");
    step = static_cast<int>(f.read_scalar("step"));
    dt = f.read_scalar("dt");
    dt_last = f.read_scalar("dt_last");
    f.read("U", U);
    if (U_older) f.read("U_older", U_older);
    if (V) {
      f.read("V", V);
      f.read("A", A);
    }
    std::vector<double> history(problem.history().size());
    f.read("solid_history", history);
    problem.restore_history(history);
    for (std::size_t i = 0; i < activations.size(); ++i) activations[i].read(f, activation_key(i), t);
    if (ep) ep->read_checkpoint(f);
    error2 = f.read_scalar("error2");
    reference2 = f.read_scalar("reference2");
    s.newton_iterations = static_cast<int>(f.read_scalar("newton_iterations"));
    s.linear_iterations = static_cast<int>(f.read_scalar("linear_iterations"));
    s.step_cuts = static_cast<int>(f.read_scalar("step_cuts"));
    newton.read_kept_jacobian(f);
    restart.reset();
  } else {
    record(0, 0.0, true);
  }
  auto finish = [&](const std::string& status, const std::string& message) {
    s.status = status;
    s.message = message;
    s.t_final = t;
    s.steps = step;
    s.assembly_s = problem.timings().residual_s + problem.timings().jacobian_s;
    s.residual_assembly_s = problem.timings().residual_s;
    s.jacobian_assembly_s = problem.timings().jacobian_s;
    s.residual_assemblies = problem.timings().residuals;
    s.jacobian_assemblies = problem.timings().jacobians;
    s.solve_s = newton.linear_solve_seconds();
    s.wall_time_s = seconds(t_start);
    s.peak_rss_mb = peak_rss_mb();
    s.cpu_time_s = cpu_seconds();
    if (ep) {
      s.cell_stage_s = ep->cell_stage_seconds();
      s.ep_diffusion_s = ep->diffusion_seconds();
      s.ep_linear_iterations = ep->linear_iterations();
    }
    if (analytic && reference2 > 0.0) s.errors["pressure_l2_relative"] = std::sqrt(error2 / reference2);
    if (rank == 0) write_summary(scene.output.directory / "summary.json", scene, s, scene.probes, widths);
    VecDestroy(&U);
    VecDestroy(&U_prev);
    VecDestroy(&R_raw);
    VecDestroy(&V);
    VecDestroy(&A);
    VecDestroy(&A_hist);
    VecDestroy(&U_older);
  };

  StopControl stop(PETSC_COMM_WORLD, options.max_wall_time_s, options.started);
  Progress progress(options.quiet, rank, planned, t, to.t_end);
  std::string stop_reason, abandoned;
  auto step_start = Clock::now();
  while (t < to.t_end - 1e-12 * to.t_end) {
    if (stop_reason = stop.reason(); !stop_reason.empty()) break;
    const double dt_try = std::min(dt, to.t_end - t);
    PH_PETSC(VecCopy(U, U_prev));
    // Cell stage: the activation ODEs over [t, t + dt] from the committed state, then the tension.
    for (auto& a : activations) a.step(t, dt_try);
    if (ep) {
      ep->advance(t, dt_try);
      if (scene.electrophysiology->tension_model) problem.set_cell_tensions(ep->cell_tensions());
    }
    problem.set_previous_state(U_prev);
    problem.set_time_step(dt_try, theta);
    // Quasi-static predictor: extrapolate the last accepted increment (saves about one Newton
    // iteration per step); kept only if the extrapolated state is admissible.
    if (U_older && dt_last > 0.0) {
      PH_PETSC(VecAXPBYPCZ(U, dt_try / dt_last, -dt_try / dt_last, 1.0, U_prev, U_older));
      problem.apply_dirichlet(U, t + dt_try);
      if (!problem.residual(U, t + dt_try, R_raw)) PH_PETSC(VecCopy(U_prev, U));
    }
    problem.apply_dirichlet(U, t + dt_try);
    double shift = 0.0;
    if (A_hist) {
      shift = 1.0 / (theta * dt_try * theta * dt_try);
      PH_PETSC(VecAXPBYPCZ(A_hist, -shift, -1.0 / (theta * theta * dt_try), 0.0, U_prev, V));
      PH_PETSC(VecAXPY(A_hist, -(1.0 - theta) / theta, A));
      problem.set_inertia(shift, A_hist);
    }
    const NewtonResult res = newton.solve(U, t + dt_try);
    if (res.abandoned) {  // undone: the run stops at the last committed step
      PH_PETSC(VecCopy(U_prev, U));
      if (ep) ep->restore();
      abandoned = "; the step from t = " + number_text(t) + " was abandoned after " + std::to_string(res.iterations) +
                  " Newton iterations";
      continue;
    }
    s.newton_iterations += res.iterations;
    s.linear_iterations += res.linear_iterations;
    if (!res.converged || !all_finite(U)) {
      PH_PETSC(VecCopy(U_prev, U));
      if (ep) ep->restore();
      ++s.step_cuts;
      dt = dt_try * to.cut_factor;
      if (dt < to.dt_min) {
        std::ostringstream msg;
        msg << "step " << step + 1 << " at t = " << t << " failed (" << res.reason << ") even with dt = " << dt_try
            << "; Newton residuals:";
        for (double r : res.residual_history) msg << " " << r;
        if (problem.porosity_failed()) msg << "; the porosity law has no solution in (0, 1) at some point";
        if (problem.worst_jacobian() <= scene.solid.min_jacobian)
          msg << "; cell " << problem.worst_cell() << " has det F = " << problem.worst_jacobian();
        finish("solve_failed", msg.str());
        throw SolveError(msg.str());
      }
      progress.note("step " + std::to_string(step + 1) + " at t = " + number_text(t) + ": Newton failed (" +
                    res.reason + "), cutting dt to " + number_text(dt));
      continue;
    }
    if (A_hist) {  // commit the new velocity and acceleration
      PH_PETSC(VecAXPBYPCZ(V, 1.0 / (theta * dt_try), -1.0 / (theta * dt_try), -(1.0 - theta) / theta, U, U_prev));
      PH_PETSC(VecWAXPY(A, shift, U, A_hist));
    }
    if (U_older) PH_PETSC(VecCopy(U_prev, U_older));
    dt_last = dt_try;
    t += dt_try;
    if (to.t_end - t < 1e-12 * to.t_end) t = to.t_end;  // no round-off at the end time
    ++step;
    if (res.iterations <= to.easy_iterations) dt = std::min(to.dt, dt * to.growth);
    if (analytic) {  // timed apart: the work-precision benchmarks report the run without it
      const auto t0 = Clock::now();
      double e2 = 0.0, r2 = 0.0;
      problem.pressure_error(U, t, [&](const Vec3& X, double time) { return analytic->pressure(X, time); }, e2, r2);
      error2 += dt_last * e2;
      reference2 += dt_last * r2;
      s.verification_s += seconds(t0);
    }
    const bool last = t >= to.t_end - 1e-12 * to.t_end;
    record(step, t, step % scene.output.every == 0 || last);  // before the commit: rates need the old history
    problem.commit_history();
    for (auto& a : activations) a.commit();
    if (ep) ep->commit();
    if (scene.checkpoint_every > 0 && step % scene.checkpoint_every == 0) {
      const auto t0 = Clock::now();
      write_checkpoint(false);
      stop.checkpoint_written(seconds(t0));
    }
    stop.step_taken(seconds(step_start));
    step_start = Clock::now();
    char detail[64];
    std::snprintf(detail, sizeof detail, "newton %d  |R| = %.3e", res.iterations,
                  res.residual_history.empty() ? 0.0 : res.residual_history.back());
    progress.step(step, t, detail);
  }
  progress.finish();
  if (!stop_reason.empty()) {
    s.checkpoint = write_checkpoint(true);
    finish("interrupted", stop_reason + abandoned);
    return s;
  }
  finish("success", "");
  return s;
}

}  // namespace poroheart
