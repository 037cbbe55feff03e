#pragma once
// The tissue contract: a pointwise, stateless (const) constitutive law in the reference
// configuration. Given F and the fiber frame it returns the 2nd Piola–Kirchhoff stress S and
// its tangent dS/dE (Chaste, 4C and svMultiPhysics return the same pair). History lives in
// explicit spans (state_n: last committed, state: being computed), so Newton may re-evaluate.
// A residual-only evaluation (tangent = false) leaves dS_dE unwritten; S, psi and the state it
// writes are bit for bit those of the evaluation with the tangent.
//
// Voigt order used for dS_dE: (11, 22, 33, 12, 23, 13); the strain side uses engineering
// shears (2 E12, 2 E23, 2 E13), so dS = dS_dE * dE_voigt.
#include <Eigen/Dense>
#include <span>

namespace poroheart {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

struct FiberFrame {  // orthonormal, reference configuration
  Vec3 f = Vec3::UnitX(), s = Vec3::UnitY(), n = Vec3::UnitZ();
};

struct TissuePoint {
  Mat3 F = Mat3::Identity();
  FiberFrame frame;
  double Ta = 0.0;  // active tension from an activation model (kPa)
  double dTa_dlambda = 0.0;  // its derivative in the fibre stretch |F f0| (kPa), where it responds to it
  double p = 0.0;   // pore / Lagrange pressure (kPa), for models that need it
  double t = 0.0, dt = 0.0;
  bool tangent = true;  // false: the caller needs S only (a residual), dS_dE is not written
  bool energy = true;   // false: the caller does not need psi (assembly), which may be left 0
  std::span<const double> state_n;
  std::span<double> state;
};

struct TissueResponse {
  Mat3 S = Mat3::Zero();     // 2nd Piola–Kirchhoff stress (kPa)
  Mat6 dS_dE;                 // tangent (kPa), written (and set) only when TissuePoint::tangent
  double psi = 0.0;           // stored energy density (kPa = mJ/mm^3·1e3), 0 where not defined
};

class TissueModel {
 public:
  virtual ~TissueModel() = default;
  virtual void evaluate(const TissuePoint& point, TissueResponse& out) const = 0;
  // History variables per point: how many, and their values in the reference state.
  virtual int state_size() const { return 0; }
  virtual void initial_state(std::span<double>) const {}
  // True for parts that only penalise volume change (J); the mixed formulation drops them.
  virtual bool volumetric() const { return false; }
  // True for active parts (stress from a tension, not from a stored energy of the passive tissue).
  virtual bool active() const { return false; }
  // True for parts whose stress depends on F and the point's own history only: not on the fibre
  // frame, the tension, the pressure or the point. On a cell where F is the same at every point
  // (Tet4, Tri3) the assembly evaluates such a part once per cell.
  virtual bool isotropic() const { return false; }
};

// Voigt index of tensor component (i, j).
constexpr int voigt_index(int i, int j) {
  return i == j ? i : (i + j == 1 ? 3 : (i + j == 3 ? 4 : 5));
}

}  // namespace poroheart
