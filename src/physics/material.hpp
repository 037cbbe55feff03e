#pragma once
// The material of one region: a sum of tissue-model summands (4C ElastHyper) and its fibers.
#include <memory>
#include <string>
#include <vector>

#include "models/tissue_model.hpp"

namespace poroheart {

struct Material {
  std::string region;
  int tag = 0;
  std::vector<std::shared_ptr<const TissueModel>> parts;
  std::vector<std::string> part_names;
  FiberFrame frame;        // constant per region (fiber import is a later stage)
  double density = 0.0;    // kg/mm^3

  // Sum of the summands' responses; `skip_volumetric` for the mixed formulation.
  void evaluate(const TissuePoint& pt, bool skip_volumetric, TissueResponse& out) const {
    out.S.setZero();
    out.dS_dE.setZero();
    out.psi = 0.0;
    TissueResponse part;
    for (const auto& m : parts) {
      if (skip_volumetric && m->volumetric()) continue;
      m->evaluate(pt, part);
      out.S += part.S;
      out.dS_dE += part.dS_dE;
      out.psi += part.psi;
    }
  }
};

}  // namespace poroheart
