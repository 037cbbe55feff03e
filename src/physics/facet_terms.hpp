#pragma once
// The boundary terms of the solid and the fluid, on one facet (Bonet & Wood 2008, ch. 9.5):
// kernels on the facet's nodes x (current positions) / X (reference). Dofs: ncomp per facet node
// (the fluid inflow: one pressure per corner).
#include "physics/solid_terms.hpp"

namespace poroheart {

// Which part of u a spring (and its dashpot) resists, by the facet's reference normal N.
enum class SpringDirection { All, Normal, Tangential };

struct FacetInput {
  CellType type = CellType::Tri3;
  int ncomp = 3;
  const Tabulation* space = nullptr;
  NodeMatrix X, u;
};
// The outward normal times the area element per unit reference measure, N dA / dxi, of a facet
// with nodes X at a point with shape derivatives dN (lines: per unit thickness).
Eigen::Vector3d facet_area_normal(const Eigen::MatrixXd& dN, const NodeMatrix& X);
// Follower pressure p on the deformed facet: R_a += p int N_a n da (n outward).
void follower_pressure(const FacetInput& in, double p, bool want_tangent, SolidCellOutput& out);
// Dead traction t0 per reference area: R_a -= int N_a t0 dA (its tangent is zero).
void dead_traction(const FacetInput& in, const Vec3& t0, bool want_tangent, SolidCellOutput& out);
// Robin spring: R_a += k int N_a P u dA, P = I, N N^T or I - N N^T (N the reference normal).
void spring(const FacetInput& in, double k, SpringDirection direction, bool want_tangent, SolidCellOutput& out);
// Prescribed fluid inflow qbar (volume per reference area and time) over a step: R_a += dt int N_a
// qbar dA on the facet's corner (pressure) nodes; `in` uses the linear facet. Its tangent is zero
// (K set only when want_tangent).
void fluid_inflow(const FacetInput& in, double qbar_dt, bool want_tangent, SolidCellOutput& out);

}  // namespace poroheart
