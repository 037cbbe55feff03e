#include "output/solid_fields.hpp"

#include <mpi.h>

#include <unordered_map>

#include "core/petsc_error.hpp"
#include "output/cell_fields.hpp"
#include "physics/facet_terms.hpp"

namespace poroheart {
namespace {

double sum_over_ranks(const SolidProblem& problem, double local) {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, problem.comm());
  return global;
}

}  // namespace

void node_fields(SolidProblem& problem, Vec U, const std::vector<std::int64_t>& nodes, std::vector<double>& u,
                 std::vector<double>& p) {
  const Mesh& mesh = problem.mesh();
  const bool has_p = problem.options().has_pressure();
  // Corner nodes carry the pressure; a mid-edge (face, centre) node takes the mean of its corners.
  std::vector<double> node_u(3 * mesh.X.size(), 0.0), node_p(has_p ? mesh.X.size() : 0, 0.0);
  const auto& higher = higher_node_corners(mesh.cells.type);
  const int corners = corner_count(mesh.cells.type);
  problem.visit_cells(U, 0.0, [&](std::size_t i, const SolidCellInput& in) {
    const auto c = mesh.cells.cell(problem.dofs().my_cells[i]);
    for (std::size_t a = 0; a < c.size(); ++a)
      for (int k = 0; k < 3; ++k) node_u[3 * c[a] + k] = in.u(static_cast<int>(a), k);
    if (in.p.size() == 0) return;  // no pressure in this cell (or none at all)
    for (int a = 0; a < corners; ++a) node_p[c[a]] = in.p(a);
    for (std::size_t e = 0; e < higher.size(); ++e) {
      double mean = 0.0;
      for (int a : higher[e]) mean += in.p(a);
      node_p[c[static_cast<std::size_t>(corners) + e]] = mean / static_cast<double>(higher[e].size());
    }
  });
  u.clear();
  p.clear();
  for (auto n : nodes) {
    u.insert(u.end(), {node_u[3 * n], node_u[3 * n + 1], node_u[3 * n + 2]});
    if (has_p) p.push_back(node_p[n]);
  }
}

std::vector<double> volume_ratios(SolidProblem& problem, Vec U) {
  std::vector<double> J(problem.dofs().my_cells.size(), 1.0);
  problem.visit_cells(U, 0.0, [&](std::size_t i, const SolidCellInput& in) { J[i] = cell_volume_ratio(in); });
  return J;
}

std::vector<double> cauchy_stresses(SolidProblem& problem, Vec U, double t) {
  const bool perfusion = problem.options().perfusion != nullptr;
  std::vector<double> sigma(9 * problem.dofs().my_cells.size(), 0.0);
  problem.visit_cells(U, t, [&](std::size_t i, const SolidCellInput& in) {
    Mat3 s;
    cell_stress(in, perfusion, s);
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) sigma[9 * i + 3 * r + q] = s(r, q);
  });
  return sigma;
}

void perfusion_fields(SolidProblem& problem, Vec U, std::vector<double>& phi, std::vector<double>& content,
                      std::vector<double>& flux) {
  const std::size_t n = problem.dofs().my_cells.size();
  phi.assign(n, 0.0);
  content.assign(n, 0.0);
  flux.assign(3 * n, 0.0);
  PerfusionCellFields f;
  problem.visit_cells(U, 0.0, [&](std::size_t i, const SolidCellInput& in) {
    if (!in.material->perfusion) return;  // impervious: no porosity, no flux
    perfusion_cell_fields(in, *in.material->perfusion, f);
    phi[i] = f.porosity;
    content[i] = f.fluid_content;
    for (int k = 0; k < 3; ++k) flux[3 * i + k] = f.flux[k];
  });
}

std::vector<double> active_tensions(SolidProblem& problem) {
  std::vector<double> Ta(problem.dofs().my_cells.size(), 0.0);
  problem.visit_cells(nullptr, 0.0, [&](std::size_t i, const SolidCellInput& in) {
    if (in.point_Ta.empty() && !in.stretch_tension) {
      Ta[i] = in.Ta;
      return;
    }
    const auto& w = in.u_space->rule->weights;
    double sum = 0.0, weight = 0.0;
    for (std::size_t q = 0; q < w.size(); ++q) {
      const double T = in.stretch_tension ? in.stretch_tension->last_tension(in.first_point + q) : in.point_Ta[q];
      sum += w[q] * T;
      weight += w[q];
    }
    Ta[i] = sum / weight;
  });
  return Ta;
}

std::vector<FiberFrame> cell_frames(SolidProblem& problem) {
  std::vector<FiberFrame> frames(problem.dofs().my_cells.size());
  problem.visit_cells(nullptr, 0.0, [&](std::size_t i, const SolidCellInput& in) {
    if (in.frames.empty()) {
      frames[i] = in.material->frame;
      return;
    }
    const FiberFrame& first = in.frames.front();
    Vec3 f = Vec3::Zero(), s = Vec3::Zero();
    for (const FiberFrame& fr : in.frames) {  // axial: align with the first point before averaging
      f += fr.f.dot(first.f) < 0.0 ? Vec3(-fr.f) : fr.f;
      s += fr.s.dot(first.s) < 0.0 ? Vec3(-fr.s) : fr.s;
    }
    frames[i] = orthonormal_frame(f.norm() > 1e-12 ? f : first.f, s);
  });
  return frames;
}

double strain_energy(SolidProblem& problem, Vec U, double t) {
  const bool perfusion = problem.options().perfusion != nullptr;
  double local = 0.0;
  problem.visit_cells(U, t, [&](std::size_t, const SolidCellInput& in) {
    Mat3 sigma;
    double energy = 0.0;
    cell_stress(in, perfusion, sigma, &energy);
    local += energy;
  });
  return sum_over_ranks(problem, local);
}

double kinetic_energy(const SolidProblem& problem, Vec V) {
  const Mat M = problem.mass();
  if (!M) throw std::logic_error("kinetic_energy needs inertia (the mass matrix)");
  PetscHandle<Vec> MV;
  PH_PETSC(VecDuplicate(V, MV.out()));
  PH_PETSC(MatMult(M, V, MV));
  PetscScalar vMv = 0.0;
  PH_PETSC(VecDot(V, MV, &vMv));
  return 0.5 * vMv;
}

double fluid_mass(SolidProblem& problem, Vec U) {
  double local = 0.0;
  problem.visit_cells(U, 0.0, [&](std::size_t, const SolidCellInput& in) {
    const Perfusion* perfusion = in.material->perfusion.get();
    if (perfusion) local += perfusion->density * cell_fluid_volume(in, *perfusion);
  });
  return sum_over_ranks(problem, local);
}

double darcy_outflow(SolidProblem& problem, Vec U, int tag) {
  const Mesh& mesh = problem.mesh();
  const Topology& topo = problem.topology();
  std::unordered_map<std::size_t, std::vector<std::size_t>> surface_facets;  // cell -> its facets on the surface
  for (auto k : problem.dofs().my_facets)
    if (mesh.facets.tags[k] == tag) surface_facets[static_cast<std::size_t>(topo.facet_cell[k])].push_back(k);
  NodeMatrix Xf(nodes_per_cell(mesh.facets.type), 3);
  double local = 0.0;
  problem.visit_cells(U, 0.0, [&](std::size_t i, const SolidCellInput& in) {
    const auto facets = surface_facets.find(problem.dofs().my_cells[i]);
    if (facets == surface_facets.end() || !in.material->perfusion) return;
    for (auto k : facets->second) {
      const auto f = mesh.facets.cell(k);
      for (std::size_t a = 0; a < f.size(); ++a) Xf.row(static_cast<Eigen::Index>(a)) = mesh.X[f[a]].transpose();
      local += facet_outflow(in, *in.material->perfusion, mesh.facets.type, Xf,
                             problem.options().facet_quadrature_degree);
    }
  });
  return sum_over_ranks(problem, local);
}

// The inflow kernel with the step's rate in place of dt qbar: its sum over a facet's nodes is the
// facet's inflow rate.
double prescribed_inflow(const SolidProblem& problem, int tag, double t) {
  const Mesh& mesh = problem.mesh();
  FacetInput fin;
  fin.type = linear_type(mesh.facets.type);
  fin.space = &tabulate(fin.type, problem.options().facet_quadrature_degree);
  const int nc = corner_count(mesh.facets.type);
  fin.X.resize(nc, 3);
  SolidCellOutput out;
  double local = 0.0;
  for (const auto& bc : problem.bcs()) {
    if (bc.kind != BcKind::FluidInflow || bc.tag != tag) continue;
    const double rate = problem.inflow_rate(bc, t);
    for (auto k : problem.dofs().my_facets) {
      if (mesh.facets.tags[k] != tag) continue;
      const auto f = mesh.facets.cell(k);
      for (int a = 0; a < nc; ++a) fin.X.row(a) = mesh.X[f[a]].transpose();
      fluid_inflow(fin, rate, false, out);
      local += out.R.sum();
    }
  }
  return sum_over_ranks(problem, local);
}

void pressure_error(SolidProblem& problem, Vec U, double t, const std::function<double(const Vec3&, double)>& exact,
                    double& error2, double& reference2) {
  double local[2] = {0.0, 0.0}, global[2] = {0.0, 0.0};
  GradientMatrix grad;
  problem.visit_cells(U, t, [&](std::size_t, const SolidCellInput& in) {
    const Tabulation& tab = *in.u_space;
    for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
      double detJ0 = 0.0;
      reference_gradients(tab.dN[q], in.X, grad, detJ0);
      const double w = tab.rule->weights[q] * detJ0;
      const Vec3 X = in.X.transpose() * tab.N[q];
      const double pe = exact(X, t), ph = in.p.dot(in.p_space->N[q]);
      local[0] += w * (ph - pe) * (ph - pe);
      local[1] += w * pe * pe;
    }
  });
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, problem.comm());
  error2 = global[0];
  reference2 = global[1];
}

}  // namespace poroheart
