// The seed's activation law driven by a given signal (models/activation/activation_signal.hpp):
// an expression that writes the built-in curve gives the same u(t); a table sampled from the
// curve reproduces sigma_a within the bound of linear interpolation, and a coarser table is
// measurably worse; an expression in x differs between points; the table's ends and the errors
// of bad signals.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "builtin_registries.hpp"
#include "core/config.hpp"
#include "core/errors.hpp"
#include "input_error.hpp"
#include "temp_dir_test.hpp"
#include "ode/cell_integrators.hpp"

using namespace poroheart;
using poroheart::testing::builtin;
namespace fs = std::filesystem;

namespace {

constexpr double sigma0 = 400.0;  // kPa, the default

// The seed's law built from a config block (YAML), relative paths starting in `dir`.
std::unique_ptr<ActivationModel> seed(const std::string& yaml, const fs::path& dir = ".") {
  const Config cfg = Config::from_map(YAML::Load(yaml), "test.yaml", dir);
  return builtin().activation.create(cfg.root());
}

// u(t, X) of a seed law, from its rhs and Jacobian: d sigma/dt at sigma = 0 is sigma_0 |u|_+, the
// Jacobian is -|u|.
double u_of(const ActivationModel& m, double t, const Eigen::Vector3d& X = Eigen::Vector3d::Zero()) {
  ActivationInputs in;
  in.X = X;
  std::vector<double> y = {0.0}, f(1), J(1);
  m.rhs(t, y, in, f);
  m.jacobian(t, y, in, J);
  return f[0] > 0.0 ? f[0] / sigma0 : J[0];
}

// sigma_a(t) at t = 0, dt, 2 dt, ... T by backward Euler.
std::vector<double> sigma_trajectory(const ActivationModel& m, double dt, double T) {
  CellIntegrator integrator(m, {CellMethod::BackwardEuler});
  std::vector<double> y = {0.0}, out = {0.0};
  const int steps = static_cast<int>(std::lround(T / dt));
  for (int k = 0; k < steps; ++k) {
    integrator.step(k * dt, dt, {}, y);
    out.push_back(m.tension((k + 1) * dt, y));
  }
  return out;
}

class ActivationSignalTest : public poroheart::testing::TempDirTest {
 protected:
  // A table of the built-in curve every h seconds over [0, T], written as t,u.
  fs::path table_of_builtin(double h, double T, const std::string& name) const {
    const auto curve = builtin().activation.create_default("seed_active_stress");
    const fs::path p = dir_ / name;
    FILE* f = std::fopen(p.c_str(), "w");
    std::fprintf(f, "t,u\n");
    for (int k = 0; k <= static_cast<int>(std::lround(T / h)); ++k)
      std::fprintf(f, "%.17g,%.17g\n", k * h, u_of(*curve, k * h));
    std::fclose(f);
    return p;
  }
  void write(const std::string& name, const std::string& text) const {
    FILE* f = std::fopen((dir_ / name).c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
};

}  // namespace

// The expression of eq. 4.195-4.196 with the default parameters gives the built-in u(t) to
// round-off, through the rise (t_up = 10 us), the plateau and the decay after t_decay.
TEST(ActivationSignal, ExpressionOfTheBuiltInCurveGivesTheSameSignal) {
  const auto curve = builtin().activation.create_default("seed_active_stress");
  const auto expr = seed(
      "{type: seed_active_stress, signal: {expression: "
      "'-30 + 35*(0.5*tanh(t/1e-5)+0.5)*tanh(t/0.1)*exp(-(t/0.54)^20)'}}");
  EXPECT_FALSE(expr->varies_in_space());
  std::vector<double> times;
  for (int k = 0; k <= 1000; ++k) times.push_back(1e-3 * k);
  for (double t = 1e-7; t < 1e-4; t *= 1.5) times.push_back(t);
  for (double t : times) EXPECT_NEAR(u_of(*expr, t), u_of(*curve, t), 1e-12) << "t = " << t;
}

// A table of the curve every h, interpolated linearly, against the curve itself: the error of
// sigma_a obeys e' = -|u_h| e + g du with |g| <= sigma_0 (sigma_a stays in [0, sigma_0]), so
// |e(t)| <= sigma_0 int |u - I_h u| dt, and on each interval of length h
// int |u - I_h u| <= h^2/8 int |u''| (the interpolation error's Green's function integrates to at
// most h^2/8). Hence |e| <= sigma_0 h^2/8 int_0^T |u''| dt, with int |u''| the total variation of
// u' (about 1.5e3 1/s^2 here: 0.077 kPa for h = 1 ms). Both are integrated by backward Euler with
// dt = h/10 (its error cancels to first order). The 10 ms table must break the 1 ms bound (its
// error is ~h^2 = 100 times larger), so a step-wise or shifted interpolation would fail.
TEST_F(ActivationSignalTest, TableOfTheCurveReproducesSigmaWithinTheInterpolationBound) {
  const double T = 0.9, dt = 1e-4;
  const auto curve = builtin().activation.create_default("seed_active_stress");
  const double g = 1e-6;  // int |u''| dt = total variation of u', on a 1 us grid (resolves t_up)
  std::vector<double> u(static_cast<std::size_t>(std::lround(T / g)) + 1);
  for (std::size_t k = 0; k < u.size(); ++k) u[k] = u_of(*curve, static_cast<double>(k) * g);
  double tv = 0.0;
  for (std::size_t k = 2; k + 1 < u.size(); ++k) tv += std::abs(u[k + 1] - u[k - 1] - (u[k] - u[k - 2])) / (2 * g);
  const std::vector<double> reference = sigma_trajectory(*curve, dt, T);
  auto worst_error = [&](double h) {
    const fs::path file = table_of_builtin(h, T, "u_" + std::to_string(static_cast<int>(h * 1e3)) + "ms.csv");
    const auto table = seed("{type: seed_active_stress, signal: {table: " + file.filename().string() + "}}", dir_);
    const std::vector<double> sigma = sigma_trajectory(*table, dt, T);
    double worst = 0.0;
    for (std::size_t k = 0; k < sigma.size(); ++k) worst = std::max(worst, std::abs(sigma[k] - reference[k]));
    return worst;
  };
  const double bound = sigma0 * 1e-3 * 1e-3 / 8.0 * tv;
  const double e1 = worst_error(1e-3), e10 = worst_error(1e-2);
  EXPECT_GT(tv, 1e3);
  EXPECT_LT(tv, 2e3);
  EXPECT_GT(e1, 0.0);
  EXPECT_LE(e1, bound) << "tv " << tv;
  EXPECT_GT(e10, bound);
  EXPECT_GT(e10 / e1, 50.0) << e1 << " " << e10;  // second order in h
}

TEST_F(ActivationSignalTest, TableIsLinearBetweenRowsAndConstantOutside) {
  write("u.csv", "t (s), u (1/s)\n0.1, -30\n0.2, 5\n\n0.4, -10\n");
  const auto m = seed("{type: seed_active_stress, signal: {table: u.csv}}", dir_);
  EXPECT_FALSE(m->varies_in_space());
  EXPECT_DOUBLE_EQ(u_of(*m, 0.0), -30.0);
  EXPECT_DOUBLE_EQ(u_of(*m, 0.1), -30.0);
  EXPECT_NEAR(u_of(*m, 0.15), -12.5, 1e-12);
  EXPECT_DOUBLE_EQ(u_of(*m, 0.2), 5.0);
  EXPECT_NEAR(u_of(*m, 0.3), -2.5, 1e-12);
  EXPECT_DOUBLE_EQ(u_of(*m, 0.4), -10.0);
  EXPECT_DOUBLE_EQ(u_of(*m, 2.0), -10.0);
}

// An activation that travels along x at 1 m/s (0.01 s per 10 mm): at t = 5 ms the point at x = 0
// contracts, the point at x = 10 mm has not started.
TEST(ActivationSignal, ExpressionInXDiffersBetweenPoints) {
  const auto m = seed("{type: seed_active_stress, signal: {expression: '-30 + 35*(t > 0.01*x/10)'}}");
  EXPECT_TRUE(m->varies_in_space());
  EXPECT_DOUBLE_EQ(u_of(*m, 0.005, {0.0, 0.0, 0.0}), 5.0);
  EXPECT_DOUBLE_EQ(u_of(*m, 0.005, {10.0, 0.0, 0.0}), -30.0);
  EXPECT_DOUBLE_EQ(u_of(*m, 0.02, {10.0, 0.0, 0.0}), 5.0);
}

TEST_F(ActivationSignalTest, BadSignalsNameTheKeyAndWhatIsWrong) {
  auto error_of = [&](const std::string& signal) {
    return input_error([&] { seed("{type: seed_active_stress, signal: " + signal + "}", dir_); });
  };
  EXPECT_NE(error_of("{expression: '1 +'}").find("is not valid: Unexpected end of expression"), std::string::npos);
  EXPECT_NE(error_of("{expression: 'v*t'}").find("unknown variable 'v'"), std::string::npos);
  EXPECT_NE(error_of("{expression: 't, x'}").find("gives 2 values"), std::string::npos);
  EXPECT_NE(error_of("{expresion: 't'}").find("did you mean 'expression'"), std::string::npos);
  EXPECT_NE(error_of("{table: u.csv, expression: 't'}").find("not both"), std::string::npos);
  write("u.csv", "t,u\n0,1\n0,2\n");
  EXPECT_NE(error_of("{table: u.csv}").find("u.csv:3: t = 0 does not increase"), std::string::npos);
  // Finite when parsed, not at t = 0.5: an InputError at run time, never a NaN tension.
  const auto m = seed("{type: seed_active_stress, signal: {expression: '5*sqrt(0.4 - t)'}}");
  EXPECT_GT(u_of(*m, 0.3), 0.0);
  const std::string late = input_error([&] { u_of(*m, 0.5); });
  EXPECT_NE(late.find("signal.expression: the expression \"5*sqrt(0.4 - t)\" gives"), std::string::npos) << late;
  EXPECT_NE(late.find("at t = 0.5 s"), std::string::npos) << late;
}
