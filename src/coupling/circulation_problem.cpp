#include "coupling/circulation_problem.hpp"

#include <algorithm>

#include "core/errors.hpp"
#include "core/petsc_error.hpp"
#include "physics/facet_terms.hpp"

namespace poroheart {

CirculationProblem::CirculationProblem(SolidProblem& solid, std::shared_ptr<const CirculationModel> model,
                                       const std::vector<CavityLink>& cavities, Preload preload)
    : SolidCoupling(solid), model_(std::move(model)), links_(cavities), step_(*model_), preload_(std::move(preload)) {
  const DofLayout& d = solid.dofs();
  if (d.n_globals != static_cast<int>(model_->states().size()))
    throw std::logic_error("CirculationProblem: the layout's global unknowns are not the model's states");
  const std::vector<std::string> names = model_->cavities();
  pressure_of_cavity_.resize(links_.size());
  for (std::size_t c = 0; c < links_.size(); ++c) {
    const auto at = std::find(names.begin(), names.end(), links_[c].name) - names.begin();
    pressure_of_cavity_[c] = model_->cavity_pressures().at(static_cast<std::size_t>(at));
    walls_.emplace_back(solid.mesh(), d, links_[c].tag, links_[c].origin, solid.options().facet_quadrature_degree,
                        "circulation.cavities." + links_[c].name + ": the wall '" + links_[c].surface + "'");
    wall_rows_.push_back(walls_.back().owned_rows());
  }
  work_.reset(solid.create_vector());
}

// The solid's pattern, the wall rows' column of their cavity's pressure, and the 0D rows: dense
// in the walls' dofs and in the states.
Mat CirculationProblem::create_matrix() const {
  const DofLayout& d = solid_.dofs();
  const bool last = d.rank == d.ranks - 1;
  std::vector<PetscInt> d_nnz, o_nnz;
  count_nonzeros(solid_.mesh(), d, d_nnz, o_nnz);
  std::vector<PetscInt> all_walls;
  for (const auto& rows : wall_rows_) all_walls.insert(all_walls.end(), rows.begin(), rows.end());
  std::sort(all_walls.begin(), all_walls.end());
  all_walls.erase(std::unique(all_walls.begin(), all_walls.end()), all_walls.end());
  for (PetscInt row : all_walls) (last ? d_nnz : o_nnz)[row - d.first_owned] += static_cast<PetscInt>(links_.size());
  PetscInt mine = static_cast<PetscInt>(all_walls.size()), on_others = 0;
  const PetscInt others = last ? 0 : mine;
  MPI_Allreduce(&others, &on_others, 1, MPIU_INT, MPI_SUM, d.comm);
  if (last)
    for (int i = 0; i < d.n_globals; ++i) {
      d_nnz[d.global_row(i) - d.first_owned] = d.n_globals + mine;
      o_nnz[d.global_row(i) - d.first_owned] = on_others;
    }
  Mat A = create_aij_matrix(d, d_nnz, o_nnz);
  PH_PETSC(MatSetOption(A, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  return A;
}

void CirculationProblem::initial_state(Vec U) const {
  PH_PETSC(VecZeroEntries(U));
  const DofLayout& d = solid_.dofs();
  const std::vector<CirculationState> s = model_->states();
  if (d.rank == d.ranks - 1)
    for (int i = 0; i < d.n_globals; ++i) PH_PETSC(VecSetValue(U, d.global_row(i), s[i].initial, INSERT_VALUES));
  PH_PETSC(VecAssemblyBegin(U));  // collective
  PH_PETSC(VecAssemblyEnd(U));
}

// Collective (VecAssembly): the last rank sets nothing from other ranks.
Eigen::VectorXd CirculationProblem::states(Vec U) const {
  const DofLayout& d = solid_.dofs();
  Eigen::VectorXd y(d.n_globals);
  if (d.rank == d.ranks - 1) {
    const PetscScalar* u;
    PH_PETSC(VecGetArrayRead(U, &u));
    for (int i = 0; i < d.n_globals; ++i) y(i) = u[d.global_row(i) - d.first_owned];
    PH_PETSC(VecRestoreArrayRead(U, &u));
  }
  MPI_Bcast(y.data(), d.n_globals, MPI_DOUBLE, d.ranks - 1, d.comm);
  return y;
}

Eigen::VectorXd CirculationProblem::volumes(const SolidProblem::LocalValues& u) const {
  Eigen::VectorXd V(static_cast<Eigen::Index>(walls_.size()));
  for (std::size_t c = 0; c < walls_.size(); ++c) V(static_cast<Eigen::Index>(c)) = walls_[c].volume(std::cref(u));
  return V;
}

Eigen::VectorXd CirculationProblem::volumes(Vec U) {
  SolidProblem::LocalValues u(solid_, U);
  return volumes(u);
}

void CirculationProblem::set_pressures(const Eigen::VectorXd& y) {
  for (std::size_t c = 0; c < links_.size(); ++c) solid_.set_pressure(links_[c].pressure_bc, y(pressure_of_cavity_[c]));
}

void CirculationProblem::initial_acceleration(Vec U, double t, Vec A) {
  set_pressures(states(U));
  solid_.initial_acceleration(U, t, A);
}

void CirculationProblem::begin_step(const ThetaStep& step) {
  solid_.begin_step(step);
  y_n_ = states(step.U_n);
  step_.begin(step.t - step.dt, step.dt, step.theta, y_n_, volumes(step.U_n));
  preloading_ = step.t <= preload_.duration * (1.0 + 1e-12);
}

CirculationResidual CirculationProblem::zero_d_residual(const Eigen::VectorXd& y, const Eigen::VectorXd& V,
                                                        double t) const {
  CirculationResidual res;
  if (!preloading_) {
    step_.residual(y, V, res);
    return res;
  }
  // y_i = its target: the cavities' pressures on their ramp, the rest held.
  Eigen::VectorXd target = y_n_;
  for (std::size_t c = 0; c < links_.size(); ++c)
    target(pressure_of_cavity_[c]) = preload_.pressures[c] * t / preload_.duration;
  res.r = y - target;
  res.dr_dy = Eigen::MatrixXd::Identity(y.size(), y.size());
  res.dr_dV = Eigen::MatrixXd::Zero(y.size(), V.size());
  return res;
}

bool CirculationProblem::residual(Vec U, double t, Vec R) {
  const Eigen::VectorXd y = states(U);
  set_pressures(y);
  const bool ok = solid_.residual(U, t, R);
  const CirculationResidual res = zero_d_residual(y, volumes(U), t);
  const DofLayout& d = solid_.dofs();
  if (d.rank == d.ranks - 1) {
    PetscScalar* r;
    PH_PETSC(VecGetArray(R, &r));
    for (int i = 0; i < d.n_globals; ++i) r[d.global_row(i) - d.first_owned] = res.r(i);
    PH_PETSC(VecRestoreArray(R, &r));
  }
  return ok;
}

void CirculationProblem::jacobian(Vec U, double t, Mat J) {
  const Eigen::VectorXd y = states(U);
  set_pressures(y);
  CirculationResidual res;
  const DofLayout& d = solid_.dofs();
  const bool last = d.rank == d.ranks - 1;
  std::vector<PetscInt> globals(static_cast<std::size_t>(d.n_globals));
  for (int i = 0; i < d.n_globals; ++i) globals[i] = d.global_row(i);

  // Per cavity, dV/du (into the 0D rows) and dR_u/dp = int N n da (the pressure's column),
  // each assembled over the ranks, then added at the wall rows this rank owns.
  std::vector<std::vector<double>> dV_du(walls_.size()), dR_dp(walls_.size());
  FacetInput fin;
  fin.type = solid_.mesh().facets.type;
  fin.ncomp = d.ncomp;
  fin.space = &tabulate(fin.type, solid_.options().facet_quadrature_degree);
  const int nf = nodes_per_cell(fin.type);
  fin.X.resize(nf, 3);
  fin.u.resize(nf, 3);
  SolidCellOutput out;
  std::vector<PetscInt> idx;
  {
    SolidProblem::LocalValues u(solid_, U);  // one ghost update for the volumes and their derivatives
    res = zero_d_residual(y, volumes(u), t);
    for (std::size_t c = 0; c < walls_.size(); ++c) {
      auto owned_values = [&](std::vector<double>& into) {
        PH_PETSC(VecAssemblyBegin(work_));
        PH_PETSC(VecAssemblyEnd(work_));
        const PetscScalar* w;
        PH_PETSC(VecGetArrayRead(work_, &w));
        for (PetscInt row : wall_rows_[c]) into.push_back(w[row - d.first_owned]);
        PH_PETSC(VecRestoreArrayRead(work_, &w));
      };
      PH_PETSC(VecZeroEntries(work_));
      walls_[c].add_volume_gradient(std::ref(u), work_);
      owned_values(dV_du[c]);
      PH_PETSC(VecZeroEntries(work_));
      const Mesh& mesh = solid_.mesh();
      for (auto k : d.my_facets) {
        if (mesh.facets.tags[k] != walls_[c].tag()) continue;
        const auto f = mesh.facets.cell(k);
        idx.clear();
        fin.u.setZero();
        for (int a = 0; a < nf; ++a) {
          fin.X.row(a) = mesh.X[f[a]].transpose();
          for (int j = 0; j < d.ncomp; ++j) {
            fin.u(a, j) = u(d.u_dof[f[a]] + j);
            idx.push_back(d.u_dof[f[a]] + j);
          }
        }
        follower_pressure(fin, 1.0, false, out);
        PH_PETSC(VecSetValues(work_, static_cast<PetscInt>(idx.size()), idx.data(), out.R.data(), ADD_VALUES));
      }
      owned_values(dR_dp[c]);
    }
  }
  solid_.jacobian(U, t, J, [&](Mat A) {
    for (std::size_t c = 0; c < walls_.size(); ++c) {
      const PetscInt p_col = d.global_row(pressure_of_cavity_[c]);
      const std::vector<PetscInt>& rows = wall_rows_[c];
      for (std::size_t k = 0; k < rows.size(); ++k) PH_PETSC(MatSetValue(A, rows[k], p_col, dR_dp[c][k], ADD_VALUES));
      // 0D row i, wall column: dr_i/dV_c dV_c/du
      std::vector<double> block(static_cast<std::size_t>(d.n_globals) * rows.size());
      for (int i = 0; i < d.n_globals; ++i)
        for (std::size_t k = 0; k < rows.size(); ++k) block[i * rows.size() + k] = res.dr_dV(i, c) * dV_du[c][k];
      PH_PETSC(MatSetValues(A, d.n_globals, globals.data(), static_cast<PetscInt>(rows.size()), rows.data(),
                            block.data(), ADD_VALUES));
    }
    if (!last) return;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dr_dy = res.dr_dy;
    PH_PETSC(MatSetValues(A, d.n_globals, globals.data(), d.n_globals, globals.data(), dr_dy.data(), ADD_VALUES));
  });
}

}  // namespace poroheart
