#pragma once
// The activation of one region of the solid (time/activation_stage.hpp holds one per region):
// the ODEs of the region's activation model over each step from the committed state, and the
// tension they hand to the solid problem. Integrated once for the whole region; or, when the
// model varies in space (a space–time signal u(t, X)), at every quadrature point of the region
// with its reference position, each point's tension reaching that point.
#include <memory>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "physics/solid_problem.hpp"
#include "ode/cell_integrators.hpp"

namespace poroheart {

class RegionActivation {
 public:
  // The initial state; its tension reaches the problem. Collective.
  RegionActivation(const Material& material, SolidProblem& problem, const CellIntegratorOptions& options);

  // The trial state over [t, t + dt] from the committed one; its tension reaches the problem.
  // Collective: an error at a point of one rank is thrown on every rank.
  void step(double t, double dt);
  void commit() { y_n_ = y_; }

  const Material& material() const { return material_; }
  bool integrates_ode() const { return !material_.activation->states().empty(); }
  // The region's tension (kPa) of the last step: where it varies in space, its volume mean.
  double tension() const { return Ta_; }

  // The committed state in a checkpoint, under names that start with `key`. Collective.
  void state(CheckpointState& c, const std::string& key);

 private:
  const Material& material_;
  SolidProblem& problem_;
  std::unique_ptr<CellIntegrator> integrator_;
  std::size_t n_ = 0;                                  // states per point
  bool varies_ = false;                                // one state per quadrature point
  std::vector<SolidProblem::QuadraturePoint> points_;  // my points of the region (varies_)
  std::vector<double> y_n_, y_;                        // committed and trial states (n_ per point)
  double Ta_ = 0.0;
  double apply_point_tensions(double t);  // from y_ at time t; returns the volume mean (collective)
};

}  // namespace poroheart
