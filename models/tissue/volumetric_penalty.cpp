// Volumetric penalty of the seed's heart tissue (4C "VolPenalty"):
//   W = eps (J^gamma + J^(-gamma) - 2),  S = J W'(J) C^-1,  W'(J) = eps gamma (J^(gamma-1) - J^(-gamma-1)).
#include <cmath>

#include "core/registry.hpp"
#include "models/tissue_model.hpp"
#include "models/tissue/register.hpp"

namespace poroheart {
namespace {

class VolumetricPenalty : public TissueModel {
 public:
  explicit VolumetricPenalty(const Params& p) : eps_(p["eps"]), gamma_(p["gamma"]) {}
  bool isotropic() const override { return true; }

  // Closed form (Holzapfel 2000, eq. 6.166 with p = -W'): with g = J W'(J) and dJ/dE = J C^-1,
  //   S = g C^-1,   dS/dE = (g + J^2 W'') C^-1 (x) C^-1 - 2 g I_{C^-1},
  // I_{C^-1}_ijkl = (C^-1_ik C^-1_jl + C^-1_il C^-1_jk) / 2 (Voigt columns: engineering shears).
  void evaluate(const TissuePoint& pt, TissueResponse& out) const override {
    static const int index[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};
    const double J = pt.F.determinant();
    const Mat3 Ci = (pt.F.transpose() * pt.F).inverse();
    const double Jg = gamma_ == 1.0 ? J : std::pow(J, gamma_);  // the seed's gamma = 1 without pow
    const double dW = eps_ * gamma_ * (Jg - 1.0 / Jg) / J;  // W'(J)
    const double g = J * dW;
    out.S = g * Ci;
    out.psi = eps_ * (Jg + 1.0 / Jg - 2.0);
    if (!pt.tangent) return;
    const double d2W = eps_ * gamma_ * ((gamma_ - 1.0) * Jg + (gamma_ + 1.0) / Jg) / (J * J);  // W''(J)
    const double h = g + J * J * d2W;
    for (int I = 0; I < 6; ++I)
      for (int K = 0; K < 6; ++K) {
        const int i = index[I][0], j = index[I][1], k = index[K][0], l = index[K][1];
        out.dS_dE(I, K) = h * Ci(i, j) * Ci(k, l) - g * (Ci(i, k) * Ci(j, l) + Ci(i, l) * Ci(j, k));
      }
  }
  bool volumetric() const override { return true; }

 private:
  double eps_, gamma_;
};

}  // namespace

void register_volumetric_penalty(Registry<TissueModel>& r) {
  r.add<VolumetricPenalty>("volumetric_penalty", "W = eps (J^gamma + J^-gamma - 2) (seed, 4C VolPenalty)",
                           {{"eps", "kPa", 1.0e4, Range::positive(), "penalty parameter"},
                            {"gamma", "-", 1.0, Range::positive(), "exponent"}});
}

}  // namespace poroheart
