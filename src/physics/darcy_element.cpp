#include "physics/darcy_element.hpp"

namespace poroheart {

bool mass_balance_point(const DarcyCellInput& in, const MassBalancePoint& pt, const DofVector* dJ_du,
                        SolidCellOutput& out) {
  const Perfusion& perf = *in.perfusion;
  Porosity now;
  if (!perf.porosity->evaluate(pt.J, pt.p, now)) return false;
  const double m = pt.J * now.phi, m_n = pt.previous->m;
  const double a = in.dt * in.theta / perf.viscosity;
  Permeability k;
  perf.permeability->evaluate(now.phi, *pt.frame, k);
  const Vec3 flux = a * (k.K * pt.grad_p) + in.tau * (pt.grad_p - pt.previous->grad_p) + pt.previous->flux;

  const Eigen::VectorXd& N = *pt.N;
  const int np = static_cast<int>(N.size());
  out.R.tail(np) -= pt.w * (N * (m - m_n) + pt.G * flux);
  if (!dJ_du) return true;

  const int nu = static_cast<int>(dJ_du->size());
  // d(m)/dp and d(m)/dJ; the permeability follows phi(J, p).
  const double dm_dp = pt.J * now.dphi_dp, dm_dJ = now.phi + pt.J * now.dphi_dJ;
  const Vec3 dflux_dphi = a * (k.dK_dphi * pt.grad_p);
  // Kpp -= w [dm/dp N N^T + G (a K + tau I) G^T + dphi/dp (G dflux/dphi) N^T], term by term
  // (each product straight into K, no temporaries).
  const GradientMatrix GK = pt.G * (a * k.K + in.tau * Mat3::Identity());
  const Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxNodes, 1> G_dflux = pt.G * dflux_dphi;
  auto Kpp = out.K.bottomRightCorner(np, np);
  Kpp.noalias() -= (pt.w * dm_dp) * N * N.transpose();
  Kpp.noalias() -= pt.w * GK.lazyProduct(pt.G.transpose());
  Kpp.noalias() -= (pt.w * now.dphi_dp) * G_dflux * N.transpose();
  const Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxNodes, 1> row = dm_dJ * N + now.dphi_dJ * G_dflux;
  out.K.bottomLeftCorner(np, nu).noalias() -= pt.w * row * dJ_du->transpose();
  return true;
}

bool previous_point(const DarcyCellInput& in, const FiberFrame& frame, double J_n, double p_n, const Vec3& grad_p_n,
                    PreviousPoint& out) {
  const Perfusion& perf = *in.perfusion;
  Porosity before;
  if (!perf.porosity->evaluate(J_n, p_n, before)) return false;
  out.m = J_n * before.phi;
  out.grad_p = grad_p_n;
  out.flux.setZero();
  const double b = in.dt * (1.0 - in.theta) / perf.viscosity;
  if (b != 0.0) {  // the last step's flux (not for backward Euler, theta = 1)
    Permeability k_n;
    perf.permeability->evaluate(before.phi, frame, k_n);
    out.flux = b * (k_n.K * grad_p_n);
  }
  return true;
}

}  // namespace poroheart
