// DGEMM with one column (N = 1) done as DGEMV, for the BLAS that MUMPS's triangular solves call.
// With one right-hand side MUMPS multiplies each front's factor block by a single column through
// DGEMM; Debian 12's OpenBLAS (0.3.21) packs the whole block into its GEMM buffers first, which
// costs more than the product itself (docs/porous-heart.md#speed has the measurements). Upstream
// OpenBLAS forwards such calls to GEMV since 0.3.28 (OpenMathLib/OpenBLAS pull request 4814); this
// does the same until Debian's has it. Every other call goes to the BLAS's own DGEMM. The
// executable exports dgemm_ (CMakeLists.txt), so the libraries' calls (MUMPS, ScaLAPACK, PETSc)
// come here first; the BLAS is the next definition in the load order.
#include <dlfcn.h>

#include <cctype>
#include <cstddef>
#include <cstdio>
#include <cstdlib>

namespace {

// The Fortran BLAS interface; the trailing lengths of the character arguments (gfortran's hidden
// arguments) are passed as 1: BLAS reads only the first character.
using Dgemm = void (*)(const char*, const char*, const int*, const int*, const int*, const double*, const double*,
                       const int*, const double*, const int*, const double*, double*, const int*, std::size_t,
                       std::size_t);
using Dgemv = void (*)(const char*, const int*, const int*, const double*, const double*, const int*, const double*,
                       const int*, const double*, double*, const int*, std::size_t);

template <typename F>
F next_blas(const char* name) {
  void* f = dlsym(RTLD_NEXT, name);
  if (!f) {
    std::fprintf(stderr, "poroheart: %s not found in the BLAS that called dgemm_\n", name);
    std::abort();
  }
  return reinterpret_cast<F>(f);
}

}  // namespace

// C = alpha op(A) op(B) + beta C, A m x k after op, B k x n after op.
extern "C" void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
                       const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
                       const double* beta, double* c, const int* ldc) {
  static const Dgemm gemm = next_blas<Dgemm>("dgemm_");
  static const Dgemv gemv = next_blas<Dgemv>("dgemv_");
  // k = 0 stays with GEMM: it scales C by beta, where GEMV returns at once.
  if (*n != 1 || *m <= 0 || *k <= 0) {
    gemm(transa, transb, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc, 1, 1);
    return;
  }
  // op(B) is a column of k values: B's column (stride 1) or B's row (stride ldb).
  const int incx = std::toupper(static_cast<unsigned char>(*transb)) == 'N' ? 1 : *ldb, incy = 1;
  if (std::toupper(static_cast<unsigned char>(*transa)) == 'N')
    gemv("N", m, k, alpha, a, lda, b, &incx, beta, c, &incy, 1);  // A is m x k
  else
    gemv("T", k, m, alpha, a, lda, b, &incx, beta, c, &incy, 1);  // A is k x m
}
