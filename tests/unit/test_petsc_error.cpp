// PETSc errors (core/petsc_error): the exception names our call site, the call, and keeps PETSc's
// own description of what went wrong.
#include <gtest/gtest.h>
#include <petscmat.h>

#include "core/petsc_error.hpp"

using namespace poroheart;

TEST(PetscError, KeepsPetscsMessageAndTheCallSite) {
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);  // as main() does
  Mat A;
  Vec x, y;
  ASSERT_EQ(MatCreateSeqAIJ(PETSC_COMM_SELF, 2, 2, 1, nullptr, &A), 0);
  ASSERT_EQ(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY), 0);
  ASSERT_EQ(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY), 0);
  ASSERT_EQ(VecCreateSeq(PETSC_COMM_SELF, 3, &x), 0);
  ASSERT_EQ(VecCreateSeq(PETSC_COMM_SELF, 2, &y), 0);
  std::string what;
  try {
    PH_PETSC(MatMult(A, x, y));  // a 2 x 2 matrix times a vector of 3
  } catch (const PetscFailure& e) {
    what = e.what();
  }
  PetscPopErrorHandler();
  MatDestroy(&A);
  VecDestroy(&x);
  VecDestroy(&y);
  EXPECT_NE(what.find("test_petsc_error.cpp:"), std::string::npos) << what;
  EXPECT_NE(what.find("MatMult(A, x, y)"), std::string::npos) << what;
  EXPECT_NE(what.find("PETSc error 60"), std::string::npos) << what;  // PETSC_ERR_ARG_SIZ
  EXPECT_NE(what.find("Nonconforming object sizes"), std::string::npos) << what;
  EXPECT_NE(what.find("3"), std::string::npos) << what;  // the sizes PETSc names
}

TEST(PetscError, SuccessThrowsNothing) { EXPECT_NO_THROW(PH_PETSC(PetscErrorCode(0))); }
