#include "time/region_activation.hpp"

#include "core/collectively.hpp"

namespace poroheart {

RegionActivation::RegionActivation(const Material& material, SolidProblem& problem,
                                   const CellIntegratorOptions& options)
    : material_(material),
      problem_(problem),
      integrator_(std::make_unique<CellIntegrator>(*material.activation, options)),
      n_(material.activation->states().size()),
      varies_(material.activation->varies_in_space()) {
  if (varies_) points_ = problem.region_points(material.tag);
  for (std::size_t k = 0; k < (varies_ ? points_.size() : 1); ++k)
    for (const auto& st : material.activation->states()) y_n_.push_back(st.initial);
  y_ = y_n_;
  if (varies_) {
    Ta_ = apply_point_tensions(0.0);
  } else {
    Ta_ = material.activation->tension(0.0, y_n_);
    problem.set_active_tension(material.tag, Ta_);
  }
}

void RegionActivation::step(double t, double dt) {
  y_ = y_n_;
  if (!varies_) {
    integrator_->step(t, dt, {}, y_);
    Ta_ = material_.activation->tension(t + dt, y_);
    problem_.set_active_tension(material_.tag, Ta_);
    return;
  }
  collectively(problem_.comm(), [&] {
    ActivationInputs in;
    for (std::size_t k = 0; k < points_.size(); ++k) {
      in.X = points_[k].X;
      integrator_->step(t, dt, in, std::span<double>(y_).subspan(k * n_, n_));
    }
  });
  Ta_ = apply_point_tensions(t + dt);
}

double RegionActivation::apply_point_tensions(double t) {
  double local[2] = {0.0, 0.0}, global[2];  // int Ta dV, int dV
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const double Ta = material_.activation->tension(t, std::span<const double>(y_).subspan(k * n_, n_));
    problem_.set_point_tension(points_[k].index, Ta);
    local[0] += Ta * points_[k].volume;
    local[1] += points_[k].volume;
  }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, problem_.comm());
  return global[1] > 0.0 ? global[0] / global[1] : 0.0;
}

void RegionActivation::state(CheckpointState& c, const std::string& key) {
  if (varies_) {
    c.entry(key + "points", y_n_, problem_.point_order(points_, static_cast<int>(n_)));
  } else {
    for (std::size_t k = 0; k < y_n_.size(); ++k) c.entry(key + std::to_string(k), y_n_[k]);
  }
  if (!c.reading()) return;
  y_ = y_n_;
  Ta_ = varies_ ? apply_point_tensions(c.t()) : material_.activation->tension(c.t(), y_n_);
}

}  // namespace poroheart
