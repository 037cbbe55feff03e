#pragma once
// Element matrices added at known places of a PETSc AIJ matrix: for every entry of every element,
// its index in the value array of this rank's diagonal or off-diagonal block, looked up once in
// the matrix's nonzero pattern. MatSetValues searches the row for every entry instead: 223 -> 147 ms
// per Jacobian on Land P1's Hex27 (89 x 89 blocks), 338 -> 205 ms on Land P2's Tet10
// (tools/bench/results/element_positions.md); 4 bytes per element entry.
//
// An assembly loop adds the same elements, with the same indices, in the same order every time.
// The first assembly into a matrix goes through MatSetValues and records the index lists; the
// next ones add at the positions, found again whenever the matrix or its nonzero pattern changed.
//   if (positions.begin(A)) { for each element: positions.add(idx, K); positions.end(); }
//   else { for each element: MatSetValues(...), positions.record(idx); }
// and then MatAssemblyBegin/End as always (rows of other ranks go through PETSc's stash).
#include <petscmat.h>

#include <cstddef>
#include <vector>

namespace poroheart {

class ElementPositions {
 public:
  // Before an assembly into A: true when the recorded elements' positions in A are known (call
  // add() for each element, then end()), false when the elements must go through MatSetValues
  // and record() (the record starts afresh).
  bool begin(Mat A);
  // The e-th element of this assembly (e counted by the calls): its n x n row-major block K at
  // rows and columns idx, the same idx as recorded.
  void add(const std::vector<PetscInt>& idx, const double* K);
  void end();
  void record(const std::vector<PetscInt>& idx);

 private:
  bool find_positions(Mat A);

  // The recorded elements: their index lists, one after the other, and where each starts.
  std::vector<PetscInt> indices_;
  std::vector<std::size_t> index_start_{0};
  // Per element entry (row-major blocks, one after the other): >= 0 the index into the diagonal
  // block's values, <= -2 the index -2 - p into the off-diagonal block's, -1 a row of another rank.
  std::vector<PetscInt> positions_;
  std::vector<std::size_t> position_start_;
  Mat matrix_ = nullptr;  // the matrix and pattern the positions are of
  PetscObjectState pattern_ = -1;
  // During an assembly.
  Mat diagonal_ = nullptr, off_diagonal_ = nullptr;
  PetscScalar *diagonal_values_ = nullptr, *off_diagonal_values_ = nullptr;
  std::size_t next_ = 0;
};

}  // namespace poroheart
