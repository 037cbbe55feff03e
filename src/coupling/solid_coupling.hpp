#pragma once
// The base of a problem that couples something to the solid (a 0D circulation, tied or contact
// interfaces): it solves in the solid's layout, and what it does not change it takes from the
// solid. Each coupling overrides its residual, Jacobian and matrix, and whatever else it adds.
#include "physics/solid_problem.hpp"

namespace poroheart {

class SolidCoupling : public ImplicitProblem {
 public:
  explicit SolidCoupling(SolidProblem& solid) : solid_(solid) {}

  MPI_Comm comm() const override { return solid_.comm(); }
  Vec create_vector() const override { return solid_.create_vector(); }
  double jacobian_parameter() const override { return solid_.jacobian_parameter(); }
  std::vector<FieldRows> fields() const override { return solid_.fields(); }
  MatNullSpace near_null_space() const override { return solid_.near_null_space(); }
  double assembly_seconds() const override { return solid_.assembly_seconds(); }
  bool second_order() const override { return solid_.second_order(); }
  void begin_step(const ThetaStep& step) override { solid_.begin_step(step); }
  void apply_dirichlet(Vec U, double t) const override { solid_.apply_dirichlet(U, t); }
  void initial_acceleration(Vec U, double t, Vec A) override { solid_.initial_acceleration(U, t, A); }
  const NaturalOrder& natural_order() const override { return solid_.natural_order(); }

 protected:
  SolidProblem& solid_;
};

}  // namespace poroheart
