#pragma once
// The terms of the solid's weak form at one quadrature point, one kernel per term, each adding
// its part of the cell residual R and tangent K (element dofs: the nu displacement dofs, node by
// node, then the np pressures). The cell loop (solid_element.cpp) computes the point's kinematics
// once and calls the terms its formulation has.
#include "physics/point_kinematics.hpp"

namespace poroheart {

using ElementVector = Eigen::VectorXd;
using ElementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct SolidCellOutput {
  ElementVector R;
  ElementMatrix K;
  double min_J = 1.0;       // smallest det F over the quadrature points
  bool porosity_ok = true;  // false: a point has no porosity in (0, 1)
};

// The stress of a pressure field p, S_p = -p J C^-1, and its tangent (Holzapfel 2000,
// eq. 6.166): dS_p/dE = -p J (C^-1 (x) C^-1 - 2 I_{C^-1}). Added to `stress`.
void add_pressure_stress(const PointKinematics& k, double p, bool tangent, TissueResponse& stress);

// Divergence of the stress (Bonet & Wood eqs. 9.15, 9.44): with the point weight w (quadrature
// weight times reference volume),
//   R_a += w B_a^T S,   K_ab += w [B_a^T D B_b + (Grad N_a . S Grad N_b) I].
void stress_divergence(const PointKinematics& k, const TissueResponse& stress, double w, int ncomp, bool tangent,
                       SolidCellOutput& out);

// dJ/du = B^T (J C^-1) in Voigt form: how the volume change follows the displacement dofs.
void volume_change_gradient(const PointKinematics& k, DofVector& dJ_du);

// The pressure's work in the displacement rows, -int p J C^-1 : dE, linearised in p:
//   K_u,p -= w dJ/du N^T  (N: the pressure's shape functions at the point).
void pressure_coupling(const DofVector& dJ_du, const Eigen::VectorXd& N, double w, SolidCellOutput& out);

// The incompressibility constraint of the mixed formulation (Pi = W - p (J - 1)):
//   R_p -= w (J - 1) N,   K_p,u -= w N dJ/du^T  (the transpose of pressure_coupling; dJ_du is
// read only for the tangent).
void incompressibility(double J, const DofVector& dJ_du, const Eigen::VectorXd& N, double w, bool tangent,
                       SolidCellOutput& out);

}  // namespace poroheart
