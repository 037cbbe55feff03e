// The 0D circulation models (models/circulation) and their theta-stepping
// (coupling/circulation_step.hpp): every registered model's derivatives against differences of
// q and f; a two-element Windkessel's discharge at a fixed cavity volume against its exponential
// p_ref + (p0 - p_ref) exp(-t / (R C)), first order in dt with theta = 1 and second with 1/2;
// the three-element Windkessel's distal pressure under a constant outflow and the four-element one's
// pressures under a rising outflow against their closed forms;
// the valves closing (isovolumic: the volume held) and opening.
#include <gtest/gtest.h>

#include <cmath>

#include "builtin_registries.hpp"
#include "coupling/circulation_step.hpp"

using namespace poroheart;
using poroheart::testing::builtin;

namespace {

Eigen::VectorXd initial_states(const CirculationModel& m) {
  Eigen::VectorXd y(static_cast<Eigen::Index>(m.states().size()));
  for (std::size_t i = 0; i < m.states().size(); ++i) y(static_cast<Eigen::Index>(i)) = m.states()[i].initial;
  return y;
}

std::unique_ptr<CirculationModel> make(const std::string& type, const std::string& params) {
  const YAML::Node node = YAML::Load("{type: " + type + (params.empty() ? "" : ", " + params) + "}");
  const Config config = Config::from_map(node, "test", ".");
  return builtin().circulation.create(config.root());
}

}  // namespace

TEST(CirculationModels, DerivativesMatchDifferences) {
  for (const auto& name : builtin().circulation.names()) {
    SCOPED_TRACE(name);
    const auto model = builtin().circulation.create_default(name);
    ASSERT_EQ(model->cavities().size(), model->cavity_pressures().size());
    Eigen::VectorXd y = initial_states(*model);
    for (Eigen::Index i = 0; i < y.size(); ++i) y(i) += 0.3 + 0.1 * static_cast<double>(i);  // off the initial state
    Eigen::VectorXd V = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(model->cavities().size()), 1.2e5);
    CirculationTerms at, plus, minus;
    model->evaluate(0.1, y, V, at);
    for (Eigen::Index j = 0; j < y.size(); ++j) {
      const double h = 1e-6 * (1.0 + std::abs(y(j)));
      Eigen::VectorXd yp = y, ym = y;
      yp(j) += h;
      ym(j) -= h;
      model->evaluate(0.1, yp, V, plus);
      model->evaluate(0.1, ym, V, minus);
      const Eigen::VectorXd dq = (plus.q - minus.q) / (2 * h), df = (plus.f - minus.f) / (2 * h);
      // truncation, and the cancellation of the differences (the valves' flows are large)
      const double round_q = 1e-13 * at.q.cwiseAbs().maxCoeff() / h, round_f = 1e-13 * at.f.cwiseAbs().maxCoeff() / h;
      EXPECT_LE((dq - at.dq_dy.col(j)).norm(), 1e-6 * (1.0 + dq.norm()) + round_q) << "state " << j;
      EXPECT_LE((df - at.df_dy.col(j)).norm(), 1e-6 * (1.0 + df.norm()) + round_f) << "state " << j;
    }
    for (Eigen::Index c = 0; c < V.size(); ++c) {
      Eigen::VectorXd Vp = V, Vm = V;
      Vp(c) += 1.0;
      Vm(c) -= 1.0;
      model->evaluate(0.1, y, Vp, plus);
      model->evaluate(0.1, y, Vm, minus);
      const Eigen::VectorXd dq = (plus.q - minus.q) / 2.0;
      EXPECT_LE((dq - at.dq_dV.col(c)).norm(), 1e-8 * (1.0 + dq.norm())) << "cavity " << c;
    }
  }
}

namespace {

// The largest error over [0, 5 RC] of the discharge p(t) at a fixed volume, in steps of dt.
double discharge_error(double dt, double theta) {
  const double R = 2.0e-4, C = 500.0, p_ref = 1.0, p0 = 10.0, tau = R * C;
  const auto model = make("windkessel2", "R: 2.0e-4, C: 500.0, p_ref: 1.0, p0: 10.0");
  Eigen::VectorXd y(1), V(1);
  y << p0;
  V << 1.0e5;
  double err = 0.0;
  const int steps = static_cast<int>(std::lround(5 * tau / dt));
  for (int n = 0; n < steps; ++n) {
    EXPECT_TRUE(advance_alone(*model, n * dt, dt, theta, V, V, y));
    const double t = (n + 1) * dt;
    err = std::max(err, std::abs(y(0) - (p_ref + (p0 - p_ref) * std::exp(-t / tau))));
  }
  return err / (p0 - p_ref);
}

}  // namespace

TEST(CirculationModels, WindkesselDischargeConvergesAtTheThetaOrder) {
  for (const double theta : {1.0, 0.5}) {
    const double e1 = discharge_error(0.01, theta), e2 = discharge_error(0.005, theta), e3 = discharge_error(0.0025, theta);
    const double order = std::log2(e2 / e3);
    std::printf("theta %.1f: discharge errors %.3e %.3e %.3e, order %.3f\n", theta, e1, e2, e3, order);
    EXPECT_NEAR(order, theta == 1.0 ? 1.0 : 2.0, 0.1);
    EXPECT_LT(e3, theta == 1.0 ? 5e-2 : 1e-3);
  }
}

// Constant outflow Q = -dV/dt into Z_c + (C || R_p): p_c(t) = p_ref + Q R_p (1 - exp(-t / (R_p C)))
// from p_c(0) = p_ref, and the cavity pressure p = p_c + Z_c Q. With the volume prescribed, p is
// an algebraic unknown: theta = 1 (theta = 1/2 would carry the start's inconsistency p(0) = p_ref
// undamped from step to step, the trapezoidal rule's neutral mode on algebraic unknowns).
double three_element_error(double dt) {
  const double Z = 1e-5, Rp = 1e-4, p_ref = 0.5, Q = 2.0e4, tau = 1.0;
  const auto model = make("windkessel3", "Z_c: 1.0e-5, R_p: 1.0e-4, C: 1.0e4, p_ref: 0.5, p0: 0.5");
  Eigen::VectorXd y = initial_states(*model), V(1), V_next(1);
  double err = 0.0;
  const int steps = static_cast<int>(std::lround(2 * tau / dt));
  for (int n = 0; n < steps; ++n) {
    V << 1.0e5 - Q * n * dt;
    V_next << 1.0e5 - Q * (n + 1) * dt;
    EXPECT_TRUE(advance_alone(*model, n * dt, dt, 1.0, V, V_next, y));
    const double pc = p_ref + Q * Rp * (1 - std::exp(-(n + 1) * dt / tau));
    err = std::max({err, std::abs(y(1) - pc), std::abs(y(0) - (pc + Z * Q))});
  }
  return err / (Q * Rp);
}

TEST(CirculationModels, ThreeElementWindkesselUnderConstantOutflow) {
  const double e1 = three_element_error(1e-3), e2 = three_element_error(5e-4);
  std::printf("three-element Windkessel: errors %.3e %.3e, order %.3f\n", e1, e2, std::log2(e1 / e2));
  EXPECT_LT(e2, 1e-3);
  EXPECT_NEAR(std::log2(e1 / e2), 1.0, 0.05);
}

// An outflow rising linearly, Q = a t (V = V_0 - a t^2 / 2), into the four-element Windkessel:
// the compliance follows C dp_c/dt + (p_c - p_ref)/R_p = a t, so with tau = R_p C
//   p_c(t) = p_ref + R_p a (t - tau + tau exp(-t / tau)),
// and the cavity pressure carries the impedance and the inertance, p = p_c + Z_c a t + L a.
// theta = 1 (the volume prescribed: p algebraic); first order. The error is taken over [tau/2, 2 tau]:
// the first step's flow (V_1 - V_0)/dt = a dt/2 jumps from q(0) = 0, which puts L a/2 into that
// step's pressure whatever dt.
double four_element_error(double dt) {
  const double Z = 1e-5, L = 2e-6, Rp = 1e-4, C = 1e4, p_ref = 0.5, a = 4.0e4, tau = Rp * C;
  const auto model = make("windkessel4", "Z_c: 1.0e-5, L: 2.0e-6, R_p: 1.0e-4, C: 1.0e4, p_ref: 0.5, p0: 0.5");
  Eigen::VectorXd y = initial_states(*model), V(1), V_next(1);
  double err = 0.0;
  const int steps = static_cast<int>(std::lround(2 * tau / dt));
  for (int n = 0; n < steps; ++n) {
    const double t0 = n * dt, t1 = (n + 1) * dt;
    V << 1.0e5 - a * t0 * t0 / 2;
    V_next << 1.0e5 - a * t1 * t1 / 2;
    EXPECT_TRUE(advance_alone(*model, t0, dt, 1.0, V, V_next, y));
    const double pc = p_ref + Rp * a * (t1 - tau + tau * std::exp(-t1 / tau));
    if (t1 >= tau / 2) err = std::max({err, std::abs(y(1) - pc), std::abs(y(0) - (pc + Z * a * t1 + L * a))});
  }
  return err / (Rp * a * tau);
}

TEST(CirculationModels, FourElementWindkesselUnderARampOutflow) {
  const double e1 = four_element_error(2e-3), e2 = four_element_error(1e-3);
  std::printf("four-element Windkessel: errors %.3e %.3e, order %.3f\n", e1, e2, std::log2(e1 / e2));
  EXPECT_LT(e2, 2e-3);
  EXPECT_NEAR(std::log2(e1 / e2), 1.0, 0.1);
}

// A ventricle at a constant volume between closed valves holds it (isovolumic); above the
// arterial pressure it ejects, below the atrial pressure it fills.
TEST(CirculationModels, ValvesCloseAndOpen) {
  const auto model = make("valved_windkessel", "p_atrium: 1.0, R_mv: 1.0e-6, R_av: 1.0e-6, R_closed: 1.0e3, C: 1.0e4, p_ar0: 10.0");
  CirculationTerms at;
  Eigen::VectorXd y(2), V(1);
  V << 1.0e5;
  y << 5.0, 10.0;  // between atrial and arterial pressure: both valves closed
  model->evaluate(0.0, y, V, at);
  EXPECT_LT(std::abs(at.f(0)), 1e-2);  // mm^3/s: the leak of two closed valves
  y << 12.0, 10.0;                     // ejection
  model->evaluate(0.0, y, V, at);
  EXPECT_GT(at.f(0), 1e6);             // dV/dt = -f(0) < 0
  y << 0.5, 10.0;                      // filling
  model->evaluate(0.0, y, V, at);
  EXPECT_LT(at.f(0), -1e5);
}
