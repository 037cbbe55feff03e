#pragma once
// The derivatives of a 0D model's q(y, V) and f(t, y) by forward-mode automatic differentiation
// (Eigen's AutoDiffScalar), as the tissue laws get their tangents (models/tissue/ad_tangent.hpp):
// a model writes its equations once, generic over the scalar type, as
//   template <class T> void equations(double t, const T* y, const T* V, T* q, T* f) const;
// and derives from CirculationByAD<Model>.
#include <vector>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "models/circulation_model.hpp"

namespace poroheart {

template <class Model>
class CirculationByAD : public CirculationModel {
 public:
  void evaluate(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& V, CirculationTerms& out) const override {
    using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
    const auto n = y.size(), m = V.size();
    std::vector<AD> ya(n), Va(m), q(n), f(n);
    for (Eigen::Index i = 0; i < n; ++i) ya[i] = AD(y(i), Eigen::VectorXd::Unit(n + m, i));
    for (Eigen::Index j = 0; j < m; ++j) Va[j] = AD(V(j), Eigen::VectorXd::Unit(n + m, n + j));
    static_cast<const Model&>(*this).equations(t, ya.data(), Va.data(), q.data(), f.data());
    out.q.resize(n);
    out.f.resize(n);
    out.dq_dy.setZero(n, n);
    out.dq_dV.setZero(n, m);
    out.df_dy.setZero(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      out.q(i) = q[i].value();
      out.f(i) = f[i].value();
      if (q[i].derivatives().size() == n + m) {  // a constant has no derivatives
        out.dq_dy.row(i) = q[i].derivatives().head(n).transpose();
        out.dq_dV.row(i) = q[i].derivatives().tail(m).transpose();
      }
      if (f[i].derivatives().size() == n + m) out.df_dy.row(i) = f[i].derivatives().head(n).transpose();
    }
  }
};

// A valve as a smooth diode: the flow Q = G(dp) dp for the pressure drop dp across it, with the
// conductance switching from 1/R_max (closed) to 1/R_min (open) over a pressure width delta:
//   G(dp) = 1/R_max + (1/R_min - 1/R_max) (1 + tanh(dp / delta)) / 2.
struct SmoothDiode {
  double R_min = 0.0, R_max = 0.0, delta = 0.0;
  template <class T>  // T: a plain scalar (double or AD), not an expression
  T flow(const T& dp) const {
    using std::tanh;
    const T open = 0.5 * (1.0 + tanh(dp / delta));
    return (1.0 / R_max + (1.0 / R_min - 1.0 / R_max) * open) * dp;
  }
};

}  // namespace poroheart
