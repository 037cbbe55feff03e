// The viscous summand reads its history (C_n) from the point state: checked here with an
// explicit history, since the registry-wide model tests run without one.
#include <gtest/gtest.h>

#include <array>

#include "models/registries.hpp"

using namespace poroheart;

namespace {

struct ViscousCase {
  Mat3 F, F_n;
  double dt = 0.01, eta = 0.7;
  std::array<double, 6> state_n{}, state{};
};

ViscousCase make_case() {
  ViscousCase c;
  c.F << 1.1, 0.05, 0.0, -0.02, 0.95, 0.03, 0.01, 0.0, 1.02;
  c.F_n << 1.05, 0.02, 0.0, 0.0, 0.98, 0.01, 0.0, 0.0, 1.0;
  const Mat3 Cn = c.F_n.transpose() * c.F_n;
  c.state_n = {Cn(0, 0), Cn(1, 1), Cn(2, 2), Cn(0, 1), Cn(1, 2), Cn(0, 2)};
  return c;
}

TissueResponse evaluate(const TissueModel& m, const Mat3& F, ViscousCase& c) {
  TissuePoint pt;
  pt.F = F;
  pt.dt = c.dt;
  pt.state_n = c.state_n;
  pt.state = c.state;
  TissueResponse r;
  m.evaluate(pt, r);
  return r;
}

std::unique_ptr<TissueModel> viscous(double eta) {
  Registries reg;
  register_builtin(reg);
  Params p;
  p.set("eta", eta);
  return reg.tissue.find("viscous").make(p);
}

}  // namespace

TEST(Viscous, StressIsHalfEtaTimesTheRateOfC) {
  ViscousCase c = make_case();
  const auto m = viscous(c.eta);
  const TissueResponse r = evaluate(*m, c.F, c);
  const Mat3 C = c.F.transpose() * c.F, Cn = c.F_n.transpose() * c.F_n;
  const Mat3 expected = 0.5 * c.eta * (C - Cn) / c.dt;
  EXPECT_LT((r.S - expected).norm(), 1e-12 * expected.norm());
  // The model records the current C as the history to commit.
  EXPECT_NEAR(c.state[0], C(0, 0), 1e-15);
  EXPECT_NEAR(c.state[3], C(0, 1), 1e-15);
  EXPECT_NEAR(c.state[5], C(0, 2), 1e-15);
}

TEST(Viscous, TangentMatchesFiniteDifferences) {
  ViscousCase c = make_case();
  const auto m = viscous(c.eta);
  const TissueResponse r = evaluate(*m, c.F, c);
  // dS/dE = eta/dt times the symmetric identity: check column by column against S(E + h e_v).
  const Mat3 C = c.F.transpose() * c.F;
  const double h = 1e-6;
  for (int v = 0; v < 6; ++v) {
    static const int ij[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};
    Mat3 dE = Mat3::Zero();
    const double step = v < 3 ? h : 0.5 * h;  // engineering shear
    dE(ij[v][0], ij[v][1]) += step;
    if (v >= 3) dE(ij[v][1], ij[v][0]) += step;
    // F from C + 2 dE via the symmetric square root (the model only uses C).
    Eigen::SelfAdjointEigenSolver<Mat3> plus(C + 2.0 * dE), minus(C - 2.0 * dE);
    const Mat3 Fp = plus.operatorSqrt(), Fm = minus.operatorSqrt();
    const Mat3 dS = (evaluate(*m, Fp, c).S - evaluate(*m, Fm, c).S) / (2.0 * h);
    for (int w = 0; w < 6; ++w)
      EXPECT_NEAR(r.dS_dE(w, v), dS(ij[w][0], ij[w][1]), 1e-6 * c.eta / c.dt) << "column " << v << " row " << w;
  }
  EXPECT_NEAR(r.dS_dE(0, 0), c.eta / c.dt, 1e-9);
  EXPECT_NEAR(r.dS_dE(3, 3), 0.5 * c.eta / c.dt, 1e-9);
}

TEST(Viscous, NoHistoryOrNoTimeStepMeansNoStress) {
  ViscousCase c = make_case();
  const auto m = viscous(c.eta);
  TissuePoint pt;
  pt.F = c.F;
  TissueResponse r;
  m->evaluate(pt, r);  // no history at all
  EXPECT_EQ(r.S.norm(), 0.0);
  c.dt = 0.0;
  EXPECT_EQ(evaluate(*m, c.F, c).S.norm(), 0.0);
  std::array<double, 6> init{};
  m->initial_state(init);
  EXPECT_EQ(init[0], 1.0);
  EXPECT_EQ(init[3], 0.0);
}
