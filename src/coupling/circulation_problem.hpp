#pragma once
// The solid coupled monolithically to a 0D circulation (4C cardiovascular0d; Hirschvogel et al.,
// Int J Numer Meth Biomed Eng 33 (2017) e2842): the 0D states y are the global unknowns of the
// solid's layout (DofLayout::n_globals), one Newton for both. The block system:
//   [ K_uu + p K_p   dR/dp ] [du]     [ R_u(u, p) ]      R_u: the solid's residual with the
//   [ dr/dV dV/du    dr/dy ] [dy] = - [ r(y, V(u))]      follower pressure p on each cavity wall,
// r the theta-step of the 0D model (coupling/circulation_step.hpp), V(u) the cavity volumes
// (coupling/cavity.hpp), dR/dp = int N n da on the wall. The constraint rows are dense in the
// wall's dofs and live on the last rank; Dirichlet rows and columns are eliminated with the
// solid's.
#include <memory>
#include <string>
#include <vector>

#include "coupling/cavity.hpp"
#include "coupling/circulation_step.hpp"
#include "coupling/solid_coupling.hpp"
#include "physics/solid_problem.hpp"

namespace poroheart {

// A cavity of the model: its wall and the pressure condition on it (an index into the solid's
// boundary conditions) that carries the cavity's pressure.
struct CavityLink {
  std::string name;
  std::string surface;
  int tag = -1;
  std::optional<Vec3> origin;
  std::size_t pressure_bc = 0;
};

// A passive filling before the circulation starts: over [0, duration] the cavities' pressures
// rise linearly from 0 to their end-diastolic values (kPa, per cavity) and the model's other
// states are held; from then on the model runs from the filled state (its compartments did not
// give the blood the cavities took in).
struct Preload {
  double duration = 0.0;              // s; 0: no preload
  std::vector<double> pressures;      // per cavity, in the order of the links
};

class CirculationProblem : public SolidCoupling {
 public:
  // The solid's layout must hold model.states().size() global unknowns; collective.
  CirculationProblem(SolidProblem& solid, std::shared_ptr<const CirculationModel> model,
                     const std::vector<CavityLink>& cavities, Preload preload = {});

  Mat create_matrix() const override;
  bool residual(Vec U, double t, Vec R) override;
  void jacobian(Vec U, double t, Mat J) override;
  void begin_step(const ThetaStep& step) override;
  // In equilibrium with the loads at t, the cavities' initial pressures among them.
  void initial_acceleration(Vec U, double t, Vec A) override;
  void initial_state(Vec U) const override;  // the model's initial states in the global rows

  const CirculationModel& model() const { return *model_; }
  // The states in U (every rank) and the cavity volumes (mm^3) at U (collective).
  Eigen::VectorXd states(Vec U) const;
  Eigen::VectorXd volumes(Vec U);
  Eigen::VectorXd volumes(const SolidProblem::LocalValues& u) const;  // the same, from U at my nodes
  const std::vector<CavityLink>& cavities() const { return links_; }

 private:
  std::shared_ptr<const CirculationModel> model_;
  std::vector<CavityLink> links_;
  std::vector<CavitySurface> walls_;
  std::vector<int> pressure_of_cavity_;           // index in y of each cavity's pressure
  std::vector<std::vector<PetscInt>> wall_rows_;  // per cavity: the owned rows of its wall
  CirculationStep step_;
  Preload preload_;
  bool preloading_ = false;  // the coming step ends within the preload
  Eigen::VectorXd y_n_;      // the states at the step's start
  // The 0D rows of the coming step at (y, V): the model's theta-step, or the preload's.
  CirculationResidual zero_d_residual(const Eigen::VectorXd& y, const Eigen::VectorXd& V, double t) const;
  PetscHandle<Vec> work_;                         // dV/du or dR/dp of one cavity
  void set_pressures(const Eigen::VectorXd& y);
};

}  // namespace poroheart
