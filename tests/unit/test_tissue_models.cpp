// Tissue models (models/tissue/*): every model registered by register_builtin is checked against
// the TissueModel contract (models/tissue_model.hpp): tangent vs finite differences, stress-free
// reference state, objectivity, material symmetry, symmetry of S and dS_dE, S = dpsi/dE. Known
// closed-form values pin the individual laws. A newly registered model is covered by the generic
// tests without editing this file.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/parameters.hpp"
#include "models/registries.hpp"
#include "models/tissue_model.hpp"
#include "physics/material.hpp"

#include "builtin_registries.hpp"

using namespace poroheart;

namespace {

// Voigt order (11, 22, 33, 12, 23, 13).
constexpr int kVoigtI[6] = {0, 1, 2, 0, 1, 0};
constexpr int kVoigtJ[6] = {0, 1, 2, 1, 2, 2};

Vec6 to_voigt(const Mat3& S) {
  Vec6 v;
  for (int c = 0; c < 6; ++c) v(c) = S(kVoigtI[c], kVoigtJ[c]);
  return v;
}

// Tensor increment of E for a unit increment of Voigt strain component c (engineering shear:
// gamma_12 += 1 means E12 = E21 += 1/2).
Mat3 voigt_unit_strain(int c) {
  Mat3 d = Mat3::Zero();
  if (c < 3) {
    d(c, c) = 1.0;
  } else {
    d(kVoigtI[c], kVoigtJ[c]) = 0.5;
    d(kVoigtJ[c], kVoigtI[c]) = 0.5;
  }
  return d;
}

// F = U = sqrt(C), C = I + 2E (symmetric positive definite square root).
Mat3 stretch_from_strain(const Mat3& E) {
  const Mat3 C = Mat3::Identity() + 2.0 * E;
  Eigen::SelfAdjointEigenSolver<Mat3> es(C);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  return es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
}

Mat3 green_strain(const Mat3& F) { return 0.5 * (F.transpose() * F - Mat3::Identity()); }

Mat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Mat3 A;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A(i, j) = g(rng);
  Eigen::HouseholderQR<Mat3> qr(A);
  Mat3 Q = qr.householderQ();
  if (Q.determinant() < 0) Q.col(0) *= -1.0;
  return Q;
}

// Rotation by angle about a unit axis (Rodrigues).
Mat3 axis_rotation(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

FiberFrame frame_from(const Mat3& R) {
  FiberFrame fr;
  fr.f = R.col(0);
  fr.s = R.col(1);
  fr.n = R.col(2);
  return fr;
}

FiberFrame random_frame(std::mt19937& rng) { return frame_from(random_rotation(rng)); }

FiberFrame rotate_frame(const FiberFrame& fr, const Mat3& R) {
  FiberFrame out;
  out.f = R * fr.f;
  out.s = R * fr.s;
  out.n = R * fr.n;
  return out;
}

// A random moderate deformation gradient with det F in [0.8, 1.25].
Mat3 random_F(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.2, 0.2), det(0.8, 1.25);
  for (;;) {
    Mat3 F = Mat3::Identity();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) F(i, j) += u(rng);
    const double d = F.determinant();
    if (d < 0.5) continue;
    F *= std::cbrt(det(rng) / d);
    return F;
  }
}

// Models with history see their reference history (the state they start from) and a time
// step, so that rate-dependent parts respond too.
constexpr double kTimeStep = 0.1;

TissueResponse eval(const TissueModel& m, const Mat3& F, const FiberFrame& fr) {
  std::vector<double> state_n(m.state_size()), state(m.state_size());
  m.initial_state(state_n);
  TissuePoint pt;
  pt.F = F;
  pt.frame = fr;
  pt.dt = kTimeStep;
  pt.state_n = state_n;
  pt.state = state;
  TissueResponse r;
  m.evaluate(pt, r);
  return r;
}

Mat3 stress_at_strain(const TissueModel& m, const Mat3& E, const FiberFrame& fr) {
  return eval(m, stretch_from_strain(E), fr).S;
}

// Central finite differences of S (Voigt) with respect to the Voigt strain (engineering shear).
Mat6 fd_tangent(const TissueModel& m, const Mat3& E, const FiberFrame& fr, double h) {
  Mat6 D;
  for (int c = 0; c < 6; ++c) {
    const Mat3 dE = voigt_unit_strain(c);
    D.col(c) = (to_voigt(stress_at_strain(m, E + h * dE, fr)) - to_voigt(stress_at_strain(m, E - h * dE, fr))) /
               (2.0 * h);
  }
  return D;
}

// Central finite differences of psi with respect to the Voigt strain: dpsi/dgamma_12 = S_12.
Vec6 fd_energy_gradient(const TissueModel& m, const Mat3& E, const FiberFrame& fr, double h) {
  Vec6 g;
  for (int c = 0; c < 6; ++c) {
    const Mat3 dE = voigt_unit_strain(c);
    g(c) = (eval(m, stretch_from_strain(E + h * dE), fr).psi - eval(m, stretch_from_strain(E - h * dE), fr).psi) /
           (2.0 * h);
  }
  return g;
}

struct NamedModel {
  std::string name;
  std::shared_ptr<const TissueModel> model;
};

using poroheart::testing::builtin;

// Every registered passive model (active parts have their own tests below: their stress is a
// tension, zero by default, not a response of the tissue's stored energy).
std::vector<NamedModel> all_models() {
  std::vector<NamedModel> out;
  for (const auto& name : builtin().tissue.names()) {
    std::shared_ptr<const TissueModel> m(builtin().tissue.create_default(name));
    if (!m->active()) out.push_back({name, m});
  }
  return out;
}

std::unique_ptr<TissueModel> make_with(const std::string& name, const std::map<std::string, double>& values) {
  const auto& e = builtin().tissue.find(name);
  Params p = default_params(e.params);
  for (const auto& [k, v] : values) {
    (void)p[k];  // must be a declared parameter
    p.set(k, v);
  }
  return e.make(p);
}

constexpr int kSamples = 6;

}  // namespace

TEST(TissueModels, RegistryHasTheBuiltinModels) {
  const auto names = builtin().tissue.names();
  ASSERT_GE(names.size(), 6u);
  for (const char* n : {"guccione", "guccione_isochoric", "neo_hooke", "neo_hooke_isochoric", "volumetric_penalty",
                        "volumetric_st91"})
    EXPECT_TRUE(builtin().tissue.contains(n)) << n;
}

TEST(TissueModels, TangentMatchesCentralDifferences) {
  for (const auto& [name, m] : all_models()) {
    SCOPED_TRACE(name);
    std::mt19937 rng(1234);
    for (int s = 0; s < kSamples; ++s) {
      SCOPED_TRACE("sample " + std::to_string(s));
      const Mat3 F = random_F(rng);
      const FiberFrame fr = random_frame(rng);
      const Mat3 E = green_strain(F);
      const Mat6 D = eval(*m, F, fr).dS_dE;
      ASSERT_GT(D.norm(), 0.0);
      const Mat6 Dfd = fd_tangent(*m, E, fr, 1e-5);
      EXPECT_LT((D - Dfd).norm() / D.norm(), 1e-6) << "D =\n" << D << "\nFD =\n" << Dfd;
    }
  }
}

// A residual-only evaluation (TissuePoint::tangent = false) gives S, psi and the written history
// bit for bit as the evaluation with the tangent, and leaves dS_dE alone (and with energy = false
// too, S and the history): every registered model,
// active ones included, with fibers, an active tension, a time and a history from an earlier state.
TEST(TissueModels, StressOnlyEvaluationIsBitIdentical) {
  const Mat6 untouched = Mat6::Constant(7.0);
  for (const auto& name : builtin().tissue.names()) {
    SCOPED_TRACE(name);
    const auto m = builtin().tissue.create_default(name);
    std::mt19937 rng(1717);
    for (int s = 0; s < kSamples; ++s) {
      SCOPED_TRACE("sample " + std::to_string(s));
      const std::size_t n = static_cast<std::size_t>(m->state_size());
      std::vector<double> reference(n), state_n(n), with(n), without(n);
      m->initial_state(reference);
      TissuePoint pt;
      pt.frame = random_frame(rng);
      pt.Ta = 12.5 + s;
      pt.t = 0.3;
      pt.dt = kTimeStep;
      TissueResponse r;
      pt.F = random_F(rng);  // the earlier state: its history becomes state_n
      pt.state_n = reference;
      pt.state = state_n;
      m->evaluate(pt, r);
      pt.F = random_F(rng);
      pt.state_n = state_n;
      pt.state = with;
      TissueResponse a, b;
      m->evaluate(pt, a);
      pt.tangent = false;
      pt.state = without;
      b.dS_dE = untouched;
      m->evaluate(pt, b);
      ASSERT_GT(a.S.norm(), 0.0);
      EXPECT_TRUE(a.S == b.S) << "S - S_stress_only =\n" << a.S - b.S;
      EXPECT_EQ(a.psi, b.psi);
      EXPECT_EQ(with, without);
      EXPECT_TRUE(b.dS_dE == untouched) << "dS_dE written by a stress-only evaluation:\n" << b.dS_dE;
      // Without the energy (TissuePoint::energy = false, as assembly asks): the same S and history.
      std::vector<double> no_energy(n);
      pt.energy = false;
      pt.state = no_energy;
      TissueResponse c;
      m->evaluate(pt, c);
      EXPECT_TRUE(a.S == c.S) << "S - S_without_energy =\n" << a.S - c.S;
      EXPECT_EQ(with, no_energy);
    }
  }
}

// The FD error must fall at second order toward the returned tangent: if the tangent were wrong,
// the error would level off at the size of the mistake and the ratio would be near 1.
TEST(TissueModels, FiniteDifferenceErrorFallsAtSecondOrder) {
  for (const auto& [name, m] : all_models()) {
    SCOPED_TRACE(name);
    std::mt19937 rng(99);
    for (int s = 0; s < 3; ++s) {
      const Mat3 F = random_F(rng);
      const FiberFrame fr = random_frame(rng);
      const Mat3 E = green_strain(F);
      const Mat6 D = eval(*m, F, fr).dS_dE;
      const double e1 = (D - fd_tangent(*m, E, fr, 4e-3)).norm();
      const double e2 = (D - fd_tangent(*m, E, fr, 2e-3)).norm();
      if (e1 < 1e-10 * D.norm() && e2 < 1e-10 * D.norm()) continue;  // S linear in E: differences are exact
      ASSERT_GT(e2, 0.0);
      EXPECT_NEAR(e1 / e2, 4.0, 0.4) << "e(h) = " << e1 << ", e(h/2) = " << e2;
      EXPECT_LT(e2 / D.norm(), 1e-3);  // in the asymptotic range, far above round-off
    }
  }
}

// A tangent perturbed by 1e-4 relative must be caught by the comparisons above (guards the
// tolerances against being too loose to detect a wrong tangent).
TEST(TissueModels, FiniteDifferenceCheckDetectsAWrongTangent) {
  std::mt19937 rng(7);
  const auto m = builtin().tissue.create_default("guccione");
  const Mat3 F = random_F(rng);
  const FiberFrame fr = random_frame(rng);
  const Mat3 E = green_strain(F);
  Mat6 D = eval(*m, F, fr).dS_dE;
  D(3, 4) += 1e-4 * D.norm();
  EXPECT_GT((D - fd_tangent(*m, E, fr, 1e-5)).norm() / D.norm(), 1e-6);
  const double e1 = (D - fd_tangent(*m, E, fr, 4e-3)).norm(), e2 = (D - fd_tangent(*m, E, fr, 2e-3)).norm();
  EXPECT_LT(e1 / e2, 3.5);
}

TEST(TissueModels, ReferenceStateIsStressAndEnergyFree) {
  for (const auto& [name, m] : all_models()) {
    SCOPED_TRACE(name);
    std::mt19937 rng(5);
    for (int s = 0; s < 3; ++s) {
      const TissueResponse r = eval(*m, Mat3::Identity(), random_frame(rng));
      const double scale = r.dS_dE.norm();
      ASSERT_GT(scale, 0.0);
      EXPECT_LT(r.S.norm(), 1e-12 * scale) << r.S;
      EXPECT_NEAR(r.psi, 0.0, 1e-12 * scale);
      // psi has its minimum at E = 0, so its Voigt Hessian dS_dE is positive semidefinite there.
      Eigen::SelfAdjointEigenSolver<Mat6> es(0.5 * (r.dS_dE + r.dS_dE.transpose()));
      EXPECT_GT(es.eigenvalues().minCoeff(), -1e-10 * scale) << es.eigenvalues().transpose();
    }
  }
}

// 2nd Piola–Kirchhoff stress, its tangent and psi do not change under a superposed rotation.
TEST(TissueModels, Objectivity) {
  for (const auto& [name, m] : all_models()) {
    SCOPED_TRACE(name);
    std::mt19937 rng(31);
    for (int s = 0; s < kSamples; ++s) {
      const Mat3 F = random_F(rng);
      const FiberFrame fr = random_frame(rng);
      const Mat3 Q = random_rotation(rng);
      const TissueResponse a = eval(*m, F, fr), b = eval(*m, Q * F, fr);
      ASSERT_GT(a.S.norm(), 0.0);
      EXPECT_LT((a.S - b.S).norm() / a.S.norm(), 1e-10);
      EXPECT_LT((a.dS_dE - b.dS_dE).norm() / a.dS_dE.norm(), 1e-10);
      EXPECT_NEAR(a.psi, b.psi, 1e-10 * std::abs(a.psi));
      // Only C = F^T F matters: the stretch U = sqrt(C) gives the same response.
      const TissueResponse c = eval(*m, stretch_from_strain(green_strain(F)), fr);
      EXPECT_LT((a.S - c.S).norm() / a.S.norm(), 1e-10);
    }
  }
}

// Rotating the reference configuration and the fiber frame together: F -> F R^T, frame -> R frame
// gives S -> R S R^T (and the same psi). Holds for every model whose anisotropy lives in the frame.
TEST(TissueModels, ReferenceRotationWithTheFrame) {
  for (const auto& [name, m] : all_models()) {
    SCOPED_TRACE(name);
    std::mt19937 rng(77);
    for (int s = 0; s < kSamples; ++s) {
      const Mat3 F = random_F(rng);
      const FiberFrame fr = random_frame(rng);
      const Mat3 R = random_rotation(rng);
      const TissueResponse a = eval(*m, F, fr), b = eval(*m, F * R.transpose(), rotate_frame(fr, R));
      const Mat3 expected = R * a.S * R.transpose();
      EXPECT_LT((b.S - expected).norm() / a.S.norm(), 1e-10) << b.S << "\nvs\n" << expected;
      EXPECT_NEAR(a.psi, b.psi, 1e-10 * std::abs(a.psi));
    }
  }
}

// Isotropic models ignore the frame; the Guccione laws are transversely isotropic about the fiber
// (rotations about f with the frame held fixed leave the response covariant) and depend on the frame.
TEST(TissueModels, MaterialSymmetryGroups) {
  std::mt19937 rng(8);
  for (const char* name : {"neo_hooke", "neo_hooke_isochoric", "volumetric_penalty", "volumetric_st91"}) {
    SCOPED_TRACE(name);
    const auto m = builtin().tissue.create_default(name);
    for (int s = 0; s < 3; ++s) {
      const Mat3 F = random_F(rng);
      const FiberFrame fr = random_frame(rng);
      const Mat3 R = random_rotation(rng);
      const TissueResponse a = eval(*m, F, fr), b = eval(*m, F * R.transpose(), fr);
      EXPECT_LT((b.S - R * a.S * R.transpose()).norm() / a.S.norm(), 1e-10);
      EXPECT_LT((eval(*m, F, random_frame(rng)).S - a.S).norm() / a.S.norm(), 1e-10);
    }
  }
  for (const char* name : {"guccione", "guccione_isochoric"}) {
    SCOPED_TRACE(name);
    const auto m = builtin().tissue.create_default(name);
    for (int s = 0; s < 3; ++s) {
      const Mat3 F = random_F(rng);
      const FiberFrame fr = random_frame(rng);
      const Mat3 Rf = axis_rotation(fr.f, 0.7 + s);
      const TissueResponse a = eval(*m, F, fr), b = eval(*m, F * Rf.transpose(), fr);
      EXPECT_LT((b.S - Rf * a.S * Rf.transpose()).norm() / a.S.norm(), 1e-10);
      EXPECT_NEAR(a.psi, b.psi, 1e-10 * a.psi);
      // A rotation about the sheet direction is not a symmetry.
      const Mat3 Rs = axis_rotation(fr.s, 0.7);
      const TissueResponse c = eval(*m, F * Rs.transpose(), fr);
      EXPECT_GT((c.S - Rs * a.S * Rs.transpose()).norm() / a.S.norm(), 1e-3);
    }
  }
}

// S is symmetric. For a hyperelastic law dS_dE is the Hessian of psi with respect to the Voigt
// strain with engineering shears: D(I,J) = d^2 psi / de_I de_J = C_ijkl (I = ij, J = kl), so D
// itself is symmetric, with no rescaling, by the major symmetry of C_ijkl. The matrix of
// derivatives with respect to the tensor shear components (E_kl = E_lk moved together by e, i.e.
// gamma_kl by 2e) is D diag(1,1,1,2,2,2), which is not symmetric; checked to pin the convention.
TEST(TissueModels, StressAndTangentSymmetry) {
  const Vec6 tensor_shear = (Vec6() << 1, 1, 1, 2, 2, 2).finished();
  for (const auto& [name, m] : all_models()) {
    SCOPED_TRACE(name);
    std::mt19937 rng(21);
    for (int s = 0; s < kSamples; ++s) {
      const TissueResponse r = eval(*m, random_F(rng), random_frame(rng));
      EXPECT_LT((r.S - r.S.transpose()).norm(), 1e-12 * r.S.norm());
      EXPECT_LT((r.dS_dE - r.dS_dE.transpose()).norm(), 1e-10 * r.dS_dE.norm()) << r.dS_dE;
      if (m->state_size() > 0) continue;  // the pin below is about hyperelastic Hessians
      // ... with a normal-shear coupling (Saint Venant-Kirchhoff has none: its A is symmetric too).
      if (r.dS_dE.topRightCorner<3, 3>().norm() < 1e-12 * r.dS_dE.norm()) continue;
      const Mat6 A = r.dS_dE * tensor_shear.asDiagonal();
      EXPECT_GT((A - A.transpose()).norm(), 1e-6 * A.norm());
    }
  }
}

TEST(TissueModels, StressIsTheEnergyGradient) {
  for (const auto& [name, m] : all_models()) {
    SCOPED_TRACE(name);
    if (m->state_size() > 0) continue;  // history-dependent (dissipative) parts have no stored energy
    std::mt19937 rng(4242);
    for (int s = 0; s < kSamples; ++s) {
      const Mat3 F = random_F(rng);
      const FiberFrame fr = random_frame(rng);
      const TissueResponse r = eval(*m, F, fr);
      ASSERT_NE(r.psi, 0.0) << "model provides no energy";
      const Vec6 S = to_voigt(r.S);
      const Vec6 g = fd_energy_gradient(*m, green_strain(F), fr, 1e-5);
      EXPECT_LT((S - g).norm() / S.norm(), 1e-6) << "S = " << S.transpose() << "\ndpsi/dE = " << g.transpose();
    }
  }
}

// ---- Known values -------------------------------------------------------------------------

TEST(TissueModels, NeoHookeSmallStrainTangentIsLinearElasticity) {
  const double mu = 3.0, lambda = 7.0;
  const auto m = make_with("neo_hooke", {{"mu", mu}, {"lambda", lambda}});
  const Mat6 D = eval(*m, Mat3::Identity(), FiberFrame{}).dS_dE;
  Mat6 expected = Mat6::Zero();
  expected.topLeftCorner<3, 3>().setConstant(lambda);
  for (int i = 0; i < 3; ++i) expected(i, i) += 2.0 * mu;
  for (int i = 3; i < 6; ++i) expected(i, i) = mu;  // engineering shear: tau = mu gamma
  EXPECT_LT((D - expected).norm(), 1e-12) << D;
}

TEST(TissueModels, NeoHookeUniaxialStretch) {
  const double mu = 3.0, lambda = 7.0;
  const auto m = make_with("neo_hooke", {{"mu", mu}, {"lambda", lambda}});
  for (const double l : {0.8, 1.1, 1.3}) {
    const double a = 0.93;  // lateral stretch (not volume preserving)
    const Mat3 F = Vec3(l, a, a).asDiagonal();
    const double J = l * a * a;
    const TissueResponse r = eval(*m, F, FiberFrame{});
    EXPECT_NEAR(r.S(0, 0), mu * (1.0 - 1.0 / (l * l)) + lambda * std::log(J) / (l * l), 1e-12);
    EXPECT_NEAR(r.S(1, 1), mu * (1.0 - 1.0 / (a * a)) + lambda * std::log(J) / (a * a), 1e-12);
    EXPECT_NEAR(r.S(2, 2), r.S(1, 1), 1e-12);
    EXPECT_NEAR(r.S(0, 1), 0.0, 1e-14);
    const double lnJ = std::log(J);
    EXPECT_NEAR(r.psi, 0.5 * mu * (l * l + 2 * a * a - 3.0) - mu * lnJ + 0.5 * lambda * lnJ * lnJ, 1e-12);
  }
}

TEST(TissueModels, NeoHookeSimpleShear) {
  const double mu = 2.5;
  for (const char* name : {"neo_hooke", "neo_hooke_isochoric"}) {
    SCOPED_TRACE(name);
    const auto m = make_with(name, {{"mu", mu}});
    for (const double g : {0.1, 0.4}) {
      Mat3 F = Mat3::Identity();
      F(0, 1) = g;  // x = X + g Y e_x, J = 1
      const TissueResponse r = eval(*m, F, FiberFrame{});
      // Both laws: Cauchy stress sigma = mu (B - I) (+ a pressure for the isochoric law).
      const Mat3 sigma = F * r.S * F.transpose();
      EXPECT_NEAR(sigma(0, 1), mu * g, 1e-12);
      EXPECT_NEAR(sigma(0, 0) - sigma(1, 1), mu * g * g, 1e-12);  // normal stress difference
      EXPECT_NEAR(sigma(0, 2), 0.0, 1e-14);
      EXPECT_NEAR(sigma(1, 2), 0.0, 1e-14);
      EXPECT_NEAR(r.psi, 0.5 * mu * g * g, 1e-12);
      if (std::string(name) == "neo_hooke") {
        // S = mu (I - C^-1): S11 = -mu g^2, S12 = mu g, S22 = S33 = 0.
        EXPECT_NEAR(r.S(0, 0), -mu * g * g, 1e-12);
        EXPECT_NEAR(r.S(0, 1), mu * g, 1e-12);
        EXPECT_NEAR(r.S(1, 1), 0.0, 1e-12);
        EXPECT_NEAR(r.S(2, 2), 0.0, 1e-12);
      } else {
        // S = mu (I - I1/3 C^-1), I1 = 3 + g^2.
        const double I1 = 3.0 + g * g;
        EXPECT_NEAR(r.S(2, 2), mu * (1.0 - I1 / 3.0), 1e-12);
        EXPECT_NEAR(r.S(0, 1), mu * I1 / 3.0 * g, 1e-12);
      }
    }
  }
}

TEST(TissueModels, NeoHookeIsochoricIsInsensitiveToVolume) {
  const double mu = 2.0;
  const auto m = make_with("neo_hooke_isochoric", {{"mu", mu}});
  const Mat3 F = Vec3(1.2, 0.9, 1.05).asDiagonal();
  const double J = F.determinant();
  const TissueResponse r = eval(*m, F, FiberFrame{});
  const Mat3 C = F.transpose() * F;
  const Mat3 expected = mu * std::pow(J, -2.0 / 3.0) * (Mat3::Identity() - C.trace() / 3.0 * C.inverse());
  EXPECT_LT((r.S - expected).norm(), 1e-12);
  // A pure dilatation F = j I carries no isochoric stress or energy.
  const TissueResponse d = eval(*m, 1.1 * Mat3::Identity(), FiberFrame{});
  EXPECT_LT(d.S.norm(), 1e-12);
  EXPECT_NEAR(d.psi, 0.0, 1e-12);
}

TEST(TissueModels, VolumetricLawsUnderDilatation) {
  for (const double J : {0.85, 1.2}) {
    const Mat3 F = std::cbrt(J) * Mat3::Identity();
    const double Jm23 = std::pow(J, -2.0 / 3.0);  // C^-1 = J^(-2/3) I
    {
      const double kappa = 50.0;
      const auto m = make_with("volumetric_st91", {{"kappa", kappa}});
      const TissueResponse r = eval(*m, F, FiberFrame{});
      EXPECT_LT((r.S - 0.5 * kappa * (J * J - 1.0) * Jm23 * Mat3::Identity()).norm(), 1e-10);
      EXPECT_NEAR(r.psi, 0.25 * kappa * (J * J - 1.0 - 2.0 * std::log(J)), 1e-10);
      EXPECT_TRUE(m->volumetric());
    }
    {
      const double eps = 20.0, gamma = 2.0;
      const auto m = make_with("volumetric_penalty", {{"eps", eps}, {"gamma", gamma}});
      const TissueResponse r = eval(*m, F, FiberFrame{});
      const double dW = eps * gamma * (std::pow(J, gamma - 1.0) - std::pow(J, -gamma - 1.0));
      EXPECT_LT((r.S - J * dW * Jm23 * Mat3::Identity()).norm(), 1e-10);
      EXPECT_NEAR(r.psi, eps * (std::pow(J, gamma) + std::pow(J, -gamma) - 2.0), 1e-10);
      EXPECT_TRUE(m->volumetric());
    }
  }
  for (const char* name : {"guccione", "guccione_isochoric", "neo_hooke", "neo_hooke_isochoric"})
    EXPECT_FALSE(builtin().tissue.create_default(name)->volumetric()) << name;
}

namespace {
// Land et al. 2015 benchmark parameters (problems 2 and 3).
const std::map<std::string, double> kLand = {{"C", 10.0}, {"bf", 1.0}, {"bt", 1.0}, {"bfs", 1.0}};
const std::map<std::string, double> kGucc = {{"C", 0.876}, {"bf", 18.48}, {"bt", 3.58}, {"bfs", 1.627}};
}  // namespace

// Isochoric uniaxial stretch along the fiber, F = l f f + l^-1/2 (I - f f), for the full-strain law:
//   E_ff = (l^2 - 1)/2, E_ss = E_nn = (1/l - 1)/2,  Q = bf E_ff^2 + 2 bt E_ss^2,
//   S_ff = C e^Q bf E_ff,  S_ss = S_nn = C e^Q bt E_ss.
TEST(TissueModels, GuccioneUniaxialFiberStretch) {
  for (const auto& params : {kLand, kGucc}) {
    const double C = params.at("C"), bf = params.at("bf"), bt = params.at("bt");
    const auto m = make_with("guccione", params);
    std::mt19937 rng(3);
    for (const double l : {0.9, 1.05, 1.2}) {
      const FiberFrame fr = random_frame(rng);
      const Mat3 ff = fr.f * fr.f.transpose();
      const Mat3 F = l * ff + (Mat3::Identity() - ff) / std::sqrt(l);
      const double Eff = 0.5 * (l * l - 1.0), Ess = 0.5 * (1.0 / l - 1.0);
      const double Q = bf * Eff * Eff + 2.0 * bt * Ess * Ess;
      const TissueResponse r = eval(*m, F, fr);
      const double Sff = C * std::exp(Q) * bf * Eff, Sss = C * std::exp(Q) * bt * Ess;
      EXPECT_NEAR(fr.f.dot(r.S * fr.f), Sff, 1e-12 * std::abs(Sff));
      EXPECT_NEAR(fr.s.dot(r.S * fr.s), Sss, 1e-12 * std::abs(Sff));
      EXPECT_NEAR(fr.n.dot(r.S * fr.n), Sss, 1e-12 * std::abs(Sff));
      EXPECT_NEAR(fr.f.dot(r.S * fr.s), 0.0, 1e-12 * std::abs(Sff));
      EXPECT_NEAR(r.psi, 0.5 * C * (std::exp(Q) - 1.0), 1e-12);
      // With the frame aligned with the axes the same numbers appear as components.
      const Mat3 Fx = Vec3(l, 1.0 / std::sqrt(l), 1.0 / std::sqrt(l)).asDiagonal();
      const TissueResponse rx = eval(*m, Fx, FiberFrame{});
      EXPECT_NEAR(rx.S(0, 0), Sff, 1e-12 * std::abs(Sff));
      EXPECT_NEAR(rx.S(1, 1), Sss, 1e-12 * std::abs(Sff));
      // The isochoric law equals the full one projected: J = 1, so E_bar = E and
      // S_iso = S_bar - (S_bar : C)/3 C^-1.
      const auto iso = make_with("guccione_isochoric", params);
      const TissueResponse ri = eval(*iso, Fx, FiberFrame{});
      const Vec3 c(l * l, 1.0 / l, 1.0 / l);
      const double SC = Sff * c(0) + 2.0 * Sss * c(1);
      EXPECT_NEAR(ri.S(0, 0), Sff - SC / 3.0 / c(0), 1e-12 * std::abs(Sff));
      EXPECT_NEAR(ri.S(1, 1), Sss - SC / 3.0 / c(1), 1e-12 * std::abs(Sff));
      EXPECT_NEAR(ri.psi, rx.psi, 1e-12);
    }
  }
}

// Simple shear in the fiber–sheet plane, F = I + g s f^T (x = X + g (f.X) s), so
// C = I + g (f s^T + s f^T) + g^2 f f^T:  E_ff = g^2/2, E_fs = g/2, E_ss = E_nn = 0,
//   Q = bf g^4/4 + 2 bfs (g/2)^2,  S_fs = C e^Q bfs g/2,  S_ff = C e^Q bf g^2/2.
TEST(TissueModels, GuccioneFiberSheetShear) {
  const double C = 0.876, bf = 18.48, bfs = 1.627;
  const auto m = make_with("guccione", kGucc);
  std::mt19937 rng(11);
  const FiberFrame fr = random_frame(rng);
  for (const double g : {0.05, 0.2}) {
    const Mat3 F = Mat3::Identity() + g * fr.s * fr.f.transpose();
    const double Q = bf * g * g * g * g / 4.0 + 2.0 * bfs * g * g / 4.0;
    const TissueResponse r = eval(*m, F, fr);
    EXPECT_NEAR(fr.f.dot(r.S * fr.s), C * std::exp(Q) * bfs * g / 2.0, 1e-12);
    EXPECT_NEAR(fr.f.dot(r.S * fr.f), C * std::exp(Q) * bf * g * g / 2.0, 1e-12);
    EXPECT_NEAR(fr.s.dot(r.S * fr.s), 0.0, 1e-12);
    EXPECT_NEAR(fr.n.dot(r.S * fr.f), 0.0, 1e-12);
    EXPECT_NEAR(r.psi, 0.5 * C * (std::exp(Q) - 1.0), 1e-12);
  }
}

// ---- Active stress --------------------------------------------------------------------------

// S = T f0 (x) f0 in the reference frame, whatever the deformation, with T ramped in time; the
// Cauchy stress F S F^T / J is a tension along the current fiber F f0; W = T/2 (I4 - 1).
TEST(TissueModels, ActiveFiberStress) {
  std::mt19937 rng(31);
  const auto m = make_with("active_fiber_stress", {{"T", 60.0}, {"ramp", 2.0}});
  ASSERT_TRUE(m->active());
  for (int s = 0; s < 3; ++s) {
    const Mat3 F = random_F(rng);
    const FiberFrame fr = random_frame(rng);
    TissuePoint pt;
    pt.F = F;
    pt.frame = fr;
    pt.t = 1.0;   // half way up the ramp: T = 30
    pt.Ta = 5.0;  // plus the activation model's tension
    TissueResponse r;
    m->evaluate(pt, r);
    EXPECT_LT((r.S - 35.0 * fr.f * fr.f.transpose()).norm(), 1e-12);
    EXPECT_EQ(r.dS_dE.norm(), 0.0);
    const Mat3 sigma = F * r.S * F.transpose() / F.determinant();
    const Vec3 a = (F * fr.f).normalized();
    EXPECT_LT((sigma - (a.dot(sigma * a)) * a * a.transpose()).norm(), 1e-10 * sigma.norm());
    EXPECT_GT(a.dot(sigma * a), 0.0);
    // The energy gradient: d/dE [T/2 (f.(2E + I) f - 1)] = T f (x) f.
    const Mat3 C = F.transpose() * F;
    EXPECT_NEAR(r.psi, 17.5 * (fr.f.dot(C * fr.f) - 1.0), 1e-12 * std::abs(r.psi) + 1e-14);
    pt.t = 5.0;  // past the ramp: T = 60
    m->evaluate(pt, r);
    EXPECT_LT((r.S - 65.0 * fr.f * fr.f.transpose()).norm(), 1e-12);
  }
  // Default T = 0 and no activation: no stress.
  TissuePoint rest;
  TissueResponse r;
  builtin().tissue.create_default("active_fiber_stress")->evaluate(rest, r);
  EXPECT_EQ(r.S.norm(), 0.0);
}

// A material sums its parts' stresses, but its stored energy is the passive parts' only: the
// active stress comes from a tension, not from an energy the tissue stores.
TEST(TissueModels, MaterialStoresThePassiveEnergyOnly) {
  std::mt19937 rng(33);
  Material mat;
  mat.parts.emplace_back(make_with("neo_hooke", {{"mu", 3.0}, {"lambda", 5.0}}), "neo_hooke");
  mat.parts.emplace_back(make_with("active_fiber_stress", {{"T", 60.0}}), "active_fiber_stress");
  for (int s = 0; s < 3; ++s) {
    TissuePoint pt;
    pt.F = random_F(rng);
    pt.frame = random_frame(rng);
    TissueResponse sum, passive, active;
    mat.evaluate(pt, false, sum);
    mat.parts[0].model->evaluate(pt, passive);
    mat.parts[1].model->evaluate(pt, active);
    ASSERT_NE(active.psi, 0.0);
    EXPECT_EQ(sum.psi, passive.psi);
    EXPECT_LT((sum.S - passive.S - active.S).norm(), 1e-12 * sum.S.norm());
  }
}

TEST(TissueModels, SaintVenantKirchhoffIsLinearInE) {
  std::mt19937 rng(32);
  const auto m = make_with("saint_venant_kirchhoff", {{"mu", 3.0}, {"lambda", 2.0}});
  const Mat3 F = random_F(rng);
  const Mat3 E = green_strain(F);
  const TissueResponse r = eval(*m, F, random_frame(rng));
  EXPECT_LT((r.S - (2.0 * E.trace() * Mat3::Identity() + 6.0 * E)).norm(), 1e-12);
}
