#include "physics/perfusion.hpp"

#include <algorithm>

namespace poroheart {

double rest_normal_stiffness(const std::vector<Material>& materials, int dim) {
  double M = 0.0;
  TissuePoint rest;
  TissueResponse r;
  for (const auto& m : materials) {
    m.evaluate(rest, false, r);
    for (int i = 0; i < dim; ++i) M = std::max(M, r.dS_dE(i, i));
  }
  return M;
}

}  // namespace poroheart
