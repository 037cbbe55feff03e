#pragma once
// Boundary conditions of the solid, on tagged surfaces, each scaled by a time function.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "models/tissue_model.hpp"

namespace poroheart {

// Piecewise-linear table (t, factor), constant beyond its ends; an empty table is 1.
struct TimeFunction {
  std::vector<std::pair<double, double>> table;
  double operator()(double t) const;
};

enum class BcKind {
  Dirichlet,  // prescribed displacement components
  Pressure,   // follower pressure on the deformed surface: t = -p n da
  Traction,   // dead traction per reference area
  Spring,     // Robin: t = -k u (all components) or -k (u.N) N (normal only)
};

struct BoundaryCondition {
  BcKind kind = BcKind::Dirichlet;
  std::string surface;
  int tag = 0;
  std::array<bool, 3> components{true, true, true};  // Dirichlet: which are prescribed
  Vec3 value = Vec3::Zero();                          // Dirichlet displacement / traction vector
  double magnitude = 0.0;                             // pressure (kPa) or spring stiffness (kPa/mm)
  bool normal_only = false;                           // Spring: only along the reference normal
  TimeFunction scale;
};

}  // namespace poroheart
