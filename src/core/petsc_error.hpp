#pragma once
// PETSc error codes as exceptions that keep what PETSc said and where we called it. main() pushes
// PetscReturnErrorHandler, so PETSc prints nothing and returns a code; PH_PETSC(call) turns a
// non-zero code into a PetscFailure reading
//   "src/physics/monodomain.cpp:120: KSPSolve(ksp_, b, x): PETSc error 73: Object is in wrong state: <details>"
// (PETSc's generic text for the code and its message for this error).
#include <petscsys.h>

#include <stdexcept>
#include <string>

namespace poroheart {

class PetscFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// PETSc's own words for the error `code` just returned: the generic text and the specific message.
std::string petsc_message(PetscErrorCode code);

[[noreturn]] void throw_petsc_failure(PetscErrorCode code, const char* call, const char* file, int line);

}  // namespace poroheart

#define PH_PETSC(call)                                                                     \
  do {                                                                                     \
    const PetscErrorCode ph_petsc_code_ = (call);                                          \
    if (ph_petsc_code_) ::poroheart::throw_petsc_failure(ph_petsc_code_, #call, __FILE__, __LINE__); \
  } while (0)
