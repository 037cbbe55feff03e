#pragma once
// The registries with every built-in model, built once for the unit tests.
#include "models/registries.hpp"

namespace poroheart::testing {

inline const Registries& builtin() {
  static const Registries r = [] {
    Registries reg;
    register_builtin(reg);
    return reg;
  }();
  return r;
}

}  // namespace poroheart::testing
