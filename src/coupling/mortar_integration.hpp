#pragma once
// The mortar integrals of a tied interface with dual Lagrange multipliers (Wohlmuth, SIAM J Numer
// Anal 38 (2000) 989; the segment-based integration of Puso & Laursen, CMAME 193 (2004) 601, and
// Popp et al., IJNME 79 (2009) 1354), in the reference configuration:
//   D_jj = int_Gamma Phi_j dA,        M_jl = int_Gamma Phi_j N^m_l dA,
// Phi_j the dual shape functions of slave facet e: Phi_j = sum_k A_jk N_k with
// A = D_e M_e^-1, D_e = diag(int_e N_j), M_e = (int_e N_j N_k), so that int_e Phi_j N_k = delta_jk
// int_e N_k (biorthogonality) and D is diagonal. The tie u_s = D^-1 M u_m then reproduces
// every linear field exactly where the master side covers the slave side (the patch test).
// Each slave facet is integrated over its segments: the master facets projected along the slave
// facet's normal onto its plane (the auxiliary plane), clipped against it (intervals in 2D,
// Sutherland–Hodgman polygons in 3D), split into triangles from the polygon's centroid, and a
// Gauss rule on each. D is integrated over the same segments (row sums: it stays diagonal and
// each row of D^-1 M sums to one where the slave facet is only partly covered).
// Facets: Line2 (2D), Tri3 and Quad4 (3D), linear. Plain geometry, no PETSc: unit-tested alone.
#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "mesh/mesh.hpp"
#include "models/tissue_model.hpp"

namespace poroheart {

// One linear facet of an interface side: its nodes (any numbering unique across both sides)
// and their reference coordinates.
struct MortarFacet {
  CellType type = CellType::Quad4;
  std::array<std::int64_t, 4> node{};
  std::array<Vec3, 4> X{};
  int size() const { return nodes_per_cell(type); }
};

struct MortarMatrices {
  std::map<std::int64_t, double> D;                               // slave node -> D_jj
  std::map<std::pair<std::int64_t, std::int64_t>, double> M;      // (slave node, master node) -> M_jl
  double slave_area = 0.0;    // of the slave facets (length in 2D)
  double covered_area = 0.0;  // of the segments: where a master facet lies over the slave side
};

// The integrals over the given slave facets against the candidate master facets: a master facet
// facing away is no candidate, and a point of a segment counts only where the master facet lies
// within `max_gap` (mm) of the slave facet along its normal.
MortarMatrices mortar_matrices(const std::vector<MortarFacet>& slave, const std::vector<MortarFacet>& master,
                               double max_gap);

}  // namespace poroheart
