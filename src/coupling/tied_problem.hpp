#pragma once
// Bodies tied on non-matching interfaces (seed §5.1.1.1; 4C's mortar mesh tying, Popp & Wall):
// the solid of all bodies with, on each interface, u_s = P u_m, P = D^-1 M of the dual mortar
// integrals (coupling/mortar_integration.hpp), and, porous–porous, p_s = P p_m. The dual
// multipliers make D diagonal, so they are condensed out: with T the map from the unknowns that
// stay (every row but the tied slave ones) to all of them (slave rows: P), one Newton solves
//   T^T R(U) = 0                   (the slave side's forces carried to the master side: the
//                                   total tractions balance; the multiplier t = D^-1 R_s),
//   U_s - P U_m = 0                (the tie, in the slave rows),
// with the Jacobian T^T K T + [I -P] in the slave rows: the size and layout of the bodies'
// unknowns u, p. Dirichlet rows keep their identity (a held slave dof is not tied; a held
// master dof carries nothing). The integrals are in the reference configuration, so the tie is
// linear in U and T constant: the finite-strain linearisation is the bodies' own.
#include <string>
#include <vector>

#include "core/petsc_handle.hpp"
#include "coupling/solid_coupling.hpp"
#include "physics/solid_problem.hpp"

namespace poroheart {

// One `interfaces` entry of kind tie: its slave and master surfaces of the mesh.
struct TieInterface {
  std::string name;
  std::string slave, master;
  int slave_tag = -1, master_tag = -1;
  bool pressure = false;  // porous–porous: the pore pressure tied too (its multiplier: the normal flux)
};

class TiedProblem : public SolidCoupling {
 public:
  // Collective; InputError naming the interface if its surfaces do not face each other.
  TiedProblem(SolidProblem& solid, std::vector<TieInterface> ties);

  Mat create_matrix() const override;
  bool residual(Vec U, double t, Vec R) override;
  void jacobian(Vec U, double t, Mat J) override;
  // The prescribed values, then the tie: U_s = P U_m.
  void apply_dirichlet(Vec U, double t) const override;

  // The multipliers at U: in each tied slave row, D^-1 (f_int - f_ext) of the slave body — the
  // traction (kPa) the master side exerts on the slave surface, and, in tied pressure rows, the
  // flux of fluid volume per area over the step that enters the slave side (mm); zero elsewhere.
  void multipliers(Vec U, double t, Vec out);
  const std::vector<TieInterface>& interfaces() const { return ties_; }
  long long tied_rows() const { return tied_rows_; }  // on all ranks

 private:
  std::vector<TieInterface> ties_;
  PetscHandle<Mat> T_;        // U = T U_kept: identity, slave rows P (its held master columns left out)
  PetscHandle<Mat> G_;        // slave rows: I - P (all master columns); other rows empty
  PetscHandle<Vec> D_inv_;    // 1 / D_jj in the tied slave rows, else 0
  PetscHandle<Mat> J_full_;   // the bodies' Jacobian
  PetscHandle<Mat> Q_;        // T^T J_full T
  PetscHandle<Mat> pattern_;  // the pattern of Q + G, that create_matrix copies
  PetscHandle<Vec> R_full_, work_;
  long long tied_rows_ = 0;
};

}  // namespace poroheart
