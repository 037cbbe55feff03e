#pragma once
// Analytic solutions the verification scenes are compared with (summary.json "errors").
// Both are small-strain Biot consolidation with Biot coefficient 1 and incompressible
// constituents (Skempton B = 1, undrained Poisson ratio 1/2), drained modulus from E and nu,
// mobility k/mu_f; consolidation coefficient c = (k/mu_f)(lambda + 2G).
#include <map>
#include <memory>
#include <string>

#include "models/tissue_model.hpp"

namespace poroheart {

// An analytic solution the run is compared with (summary.json "errors"): its name and the
// parameters that define it, stated independently of the scene's own model blocks.
struct VerificationSpec {
  std::string solution;                 // terzaghi | mandel
  std::map<std::string, double> parameters;
};

class AnalyticSolution {
 public:
  virtual ~AnalyticSolution() = default;
  virtual double pressure(const Vec3& X, double t) const = 0;
  // The factor a `scale: analytic` boundary condition follows (0 where the solution has none).
  virtual double boundary_factor(double) const { return 0.0; }
};

// Builds the solution a scene's `verification` block names; InputError on unknown names or
// missing parameters (the caller adds the config location).
std::unique_ptr<AnalyticSolution> make_analytic_solution(const VerificationSpec& spec);

// The parameters each solution reads, for the config schema.
const std::vector<std::string>& analytic_parameters(const std::string& solution);

}  // namespace poroheart
