#pragma once
// Boundary conditions of the solid, on tagged surfaces, each scaled by a time function.
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/expression.hpp"
#include "models/tissue_model.hpp"
#include "physics/facet_terms.hpp"

namespace poroheart {

// Piecewise-linear table (t, factor), constant beyond its ends; an empty table is 1. A
// verification scene may instead follow its analytic solution's boundary factor exactly.
struct TimeFunction {
  std::vector<std::pair<double, double>> table;
  std::function<double(double)> exact;
  double operator()(double t) const;
};

enum class BcKind {
  Dirichlet,  // prescribed displacement components
  Pressure,   // follower pressure on the deformed surface: t = -p n da
  Traction,   // dead traction per reference area
  Spring,     // Robin: t = -k P u - c P v, P = I (all), N N^T (normal) or I - N N^T (tangential)
  FluidPressure,  // prescribed pore pressure (kPa) on the surface's pressure nodes
  FluidInflow,    // prescribed inflow of fluid volume per reference area (mm/s), -Q.N
};

struct BoundaryCondition {
  BcKind kind = BcKind::Dirichlet;
  std::string surface;
  int tag = 0;
  std::array<bool, 3> components{true, true, true};  // Dirichlet: which are prescribed
  Vec3 value = Vec3::Zero();                          // Dirichlet displacement / traction vector
  // Dirichlet: the displacement as expressions of t and the reference position, one per component
  // (instead of `value`; still times the scale).
  std::vector<std::shared_ptr<const Expression>> value_expressions;
  double magnitude = 0.0;                             // pressure (kPa), spring stiffness (kPa/mm),
                                                      // fluid pressure (kPa) or inflow (mm/s)
  SpringDirection direction = SpringDirection::All;   // Spring: P of the reference normal N
  double damping = 0.0;                               // Spring: dashpot c (kPa s/mm), t = -k u - c v
  TimeFunction scale;
};

}  // namespace poroheart
