#include "fem/element_positions.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "core/petsc_error.hpp"

namespace poroheart {
namespace {

// The CSR structure of a SeqAIJ block: row starts and column indices (PETSc's own arrays).
struct Csr {
  Mat block = nullptr;
  const PetscInt *starts = nullptr, *columns = nullptr;
  explicit Csr(Mat b) : block(b) {
    PetscInt rows = 0;
    PetscBool done = PETSC_FALSE;
    PH_PETSC(MatGetRowIJ(block, 0, PETSC_FALSE, PETSC_FALSE, &rows, &starts, &columns, &done));
    if (!done) throw std::logic_error("ElementPositions: no CSR structure of an AIJ block");
  }
  ~Csr() {
    PetscInt rows = 0;
    PetscBool done = PETSC_FALSE;
    MatRestoreRowIJ(block, 0, PETSC_FALSE, PETSC_FALSE, &rows, &starts, &columns, &done);
  }
  Csr(const Csr&) = delete;
  Csr& operator=(const Csr&) = delete;
  // The value index of (row, column), -1 if the pattern has no such entry.
  PetscInt find(PetscInt row, PetscInt column) const {
    const PetscInt *first = columns + starts[row], *last = columns + starts[row + 1];
    const PetscInt* at = std::lower_bound(first, last, column);
    return at != last && *at == column ? static_cast<PetscInt>(at - columns) : -1;
  }
};

}  // namespace

void ElementPositions::record(const std::vector<PetscInt>& idx) {
  indices_.insert(indices_.end(), idx.begin(), idx.end());
  index_start_.push_back(indices_.size());
}

bool ElementPositions::begin(Mat A) {
  next_ = 0;
  PetscObjectState pattern = 0;
  PH_PETSC(MatGetNonzeroState(A, &pattern));
  if (A != matrix_ || pattern != pattern_) {
    if (index_start_.size() < 2 || !find_positions(A)) {
      // The first assembly, or A's pattern lacks a recorded entry: MatSetValues and a new record.
      matrix_ = nullptr;
      indices_.clear();
      index_start_.assign(1, 0);
      positions_.clear();
      return false;
    }
    matrix_ = A;
    pattern_ = pattern;
  }
  PetscBool mpi = PETSC_FALSE;
  PH_PETSC(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(A), MATMPIAIJ, &mpi));
  diagonal_ = A;
  off_diagonal_ = nullptr;
  if (mpi) PH_PETSC(MatMPIAIJGetSeqAIJ(A, &diagonal_, &off_diagonal_, nullptr));
  PH_PETSC(MatSeqAIJGetArray(diagonal_, &diagonal_values_));
  if (off_diagonal_) PH_PETSC(MatSeqAIJGetArray(off_diagonal_, &off_diagonal_values_));
  return true;
}

// Every recorded entry looked up in A's pattern: false if A is not AIJ or an entry is missing.
bool ElementPositions::find_positions(Mat A) {
  PetscBool seq = PETSC_FALSE, mpi = PETSC_FALSE;
  PH_PETSC(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(A), MATSEQAIJ, &seq));
  PH_PETSC(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(A), MATMPIAIJ, &mpi));
  if (!seq && !mpi) return false;
  PetscInt row_start = 0, row_end = 0, column_start = 0, column_end = 0;
  PH_PETSC(MatGetOwnershipRange(A, &row_start, &row_end));
  PH_PETSC(MatGetOwnershipRangeColumn(A, &column_start, &column_end));
  Mat diagonal = A, off_diagonal = nullptr;
  const PetscInt* garray = nullptr;  // the off-diagonal block's global columns, ascending
  PetscInt off_columns = 0;
  if (mpi) {
    PH_PETSC(MatMPIAIJGetSeqAIJ(A, &diagonal, &off_diagonal, &garray));
    PetscInt rows = 0;
    PH_PETSC(MatGetSize(off_diagonal, &rows, &off_columns));
  }
  const Csr d(diagonal);
  const std::unique_ptr<Csr> o = off_diagonal ? std::make_unique<Csr>(off_diagonal) : nullptr;
  std::size_t entries = 0;
  for (std::size_t e = 0; e + 1 < index_start_.size(); ++e)
    entries += (index_start_[e + 1] - index_start_[e]) * (index_start_[e + 1] - index_start_[e]);
  std::vector<PetscInt>().swap(positions_);
  positions_.reserve(entries);  // exactly: 4 bytes an entry
  position_start_.assign(1, 0);
  for (std::size_t e = 0; e + 1 < index_start_.size(); ++e) {
    const PetscInt* idx = indices_.data() + index_start_[e];
    const std::size_t n = index_start_[e + 1] - index_start_[e];
    for (std::size_t i = 0; i < n; ++i) {
      const PetscInt row = idx[i];
      if (row < row_start || row >= row_end) {
        positions_.insert(positions_.end(), n, -1);
        continue;
      }
      for (std::size_t j = 0; j < n; ++j) {
        const PetscInt column = idx[j];
        PetscInt p = -1;
        if (column >= column_start && column < column_end) {
          p = d.find(row - row_start, column - column_start);
        } else if (o) {
          const PetscInt* at = std::lower_bound(garray, garray + off_columns, column);
          const PetscInt q = at != garray + off_columns && *at == column
                                 ? o->find(row - row_start, static_cast<PetscInt>(at - garray))
                                 : -1;
          if (q >= 0) p = -2 - q;
        }
        if (p == -1) return false;
        positions_.push_back(p);
      }
    }
    position_start_.push_back(positions_.size());
  }
  return true;
}

void ElementPositions::add(const std::vector<PetscInt>& idx, const double* K) {
  const std::size_t e = next_++, n = idx.size();
  if (e + 1 >= index_start_.size() || index_start_[e + 1] - index_start_[e] != n ||
      !std::equal(idx.begin(), idx.end(), indices_.begin() + static_cast<std::ptrdiff_t>(index_start_[e])))
    throw std::logic_error("ElementPositions: an element differs from the recorded assembly");
  const PetscInt* p = positions_.data() + position_start_[e];
  for (std::size_t i = 0; i < n; ++i, p += n, K += n) {
    if (p[0] == -1) {  // a row of another rank: PETSc's stash sends it at MatAssemblyBegin
      const PetscInt row = idx[i], columns = static_cast<PetscInt>(n);
      PH_PETSC(MatSetValues(matrix_, 1, &row, columns, idx.data(), K, ADD_VALUES));
      continue;
    }
    for (std::size_t j = 0; j < n; ++j) {
      if (p[j] >= 0) diagonal_values_[p[j]] += K[j];
      else off_diagonal_values_[-2 - p[j]] += K[j];
    }
  }
}

void ElementPositions::end() {
  if (next_ + 1 != index_start_.size())
    throw std::logic_error("ElementPositions: fewer elements than the recorded assembly");
  PH_PETSC(MatSeqAIJRestoreArray(diagonal_, &diagonal_values_));
  if (off_diagonal_) PH_PETSC(MatSeqAIJRestoreArray(off_diagonal_, &off_diagonal_values_));
}

}  // namespace poroheart
