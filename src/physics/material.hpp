#pragma once
// The material of one region: a sum of tissue-model summands (4C ElastHyper) and its fibers.
#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "models/activation_model.hpp"
#include "models/tissue_model.hpp"

namespace poroheart {

struct Perfusion;

// One summand of a material and the properties the cell loops test for every summand at every
// point, asked of the model once here.
struct MaterialPart {
  std::shared_ptr<const TissueModel> model;
  std::string name;  // its registry type
  int state_size = 0;
  bool volumetric = false, isotropic = false, active = false;
  MaterialPart(std::shared_ptr<const TissueModel> m, std::string type)
      : model(std::move(m)),
        name(std::move(type)),
        state_size(model->state_size()),
        volumetric(model->volumetric()),
        isotropic(model->isotropic()),
        active(model->active()) {}
};

struct Material {
  std::string region;
  int tag = 0;
  std::vector<MaterialPart> parts;
  FiberFrame frame;        // constant per region (fiber import is a later stage)
  double density = 0.0;    // kg/mm^3
  // The region's activation model (its tension Ta reaches the active tissue parts), or none.
  std::shared_ptr<const ActivationModel> activation;
  std::string activation_name;
  // The region's Darcy flow (physics/perfusion.hpp), or none: an impervious region, no pore
  // pressure at its nodes.
  std::shared_ptr<const Perfusion> perfusion;

  // History values per point: the summands' states one after the other.
  int state_size() const {
    int n = 0;
    for (const auto& m : parts) n += m.state_size;
    return n;
  }
  void initial_state(std::span<double> state) const {
    for (const auto& m : parts) {
      m.model->initial_state(state.first(m.state_size));
      state = state.subspan(m.state_size);
    }
  }
  std::vector<std::string> part_names() const {
    std::vector<std::string> names;
    for (const auto& m : parts) names.push_back(m.name);
    return names;
  }

  // Copies the isotropic summands' history from one point's slice to another's: where F is the
  // same at every point of a cell they are evaluated at its first point only (solid_cell).
  void copy_isotropic_state(std::span<const double> from, std::span<double> to) const {
    std::size_t offset = 0;
    for (const auto& m : parts) {
      const std::size_t n = static_cast<std::size_t>(m.state_size);
      if (m.isotropic) std::copy_n(from.subspan(offset, n).begin(), n, to.subspan(offset, n).begin());
      offset += n;
    }
  }

  // Which summands evaluate() sums: all of them, only the isotropic ones (TissueModel::isotropic:
  // the same stress at every point of a cell where F is constant), or only the others.
  enum class Parts { all, isotropic, directional };

  // Sum of the summands' responses; `skip_volumetric` for the mixed formulation. Each summand
  // sees its own slice of the point's history (pt.state_n / pt.state may be empty: no history).
  // dS_dE only when pt.tangent. psi is the stored energy of the passive summands: an active
  // part's stress comes from a tension, and the energy it does work with is not stored.
  void evaluate(const TissuePoint& pt, bool skip_volumetric, TissueResponse& out, Parts which = Parts::all) const {
    out.S.setZero();
    if (pt.tangent) out.dS_dE.setZero();
    out.psi = 0.0;
    TissueResponse part;
    TissuePoint own = pt;
    std::size_t offset = 0;
    for (const auto& m : parts) {
      const std::size_t n = static_cast<std::size_t>(m.state_size);
      const bool has_history = pt.state_n.size() >= offset + n;
      own.state_n = has_history ? pt.state_n.subspan(offset, n) : std::span<const double>{};
      own.state = has_history ? pt.state.subspan(offset, n) : std::span<double>{};
      offset += n;
      if (skip_volumetric && m.volumetric) continue;
      if (which != Parts::all && m.isotropic != (which == Parts::isotropic)) continue;
      part.psi = 0.0;
      m.model->evaluate(own, part);
      out.S += part.S;
      if (pt.tangent) out.dS_dE += part.dS_dE;
      if (!m.active) out.psi += part.psi;
    }
  }
};

// The shear modulus of the materials at rest, for the P1-P1 pressure projection: the largest over
// the materials of the mean of their shear tangents dS_ij/d(2 E_ij) (i != j) at F = I, the
// volumetric parts left out as the mixed formulation leaves them out (mu for Neo-Hooke).
inline double rest_shear_modulus(const std::vector<Material>& materials, int dim) {
  double mu = 0.0;
  TissuePoint rest;
  rest.tangent = true;
  TissueResponse r;
  const std::vector<int> shear = dim == 3 ? std::vector<int>{3, 4, 5} : std::vector<int>{3};
  for (const auto& m : materials) {
    m.evaluate(rest, true, r);
    double sum = 0.0;
    for (int i : shear) sum += r.dS_dE(i, i);
    mu = std::max(mu, sum / static_cast<double>(shear.size()));
  }
  return mu;
}

}  // namespace poroheart
