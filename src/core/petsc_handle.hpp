#pragma once
// An owning handle of a PETSc object (Vec, Mat, KSP, SNES, IS, VecScatter or PetscSF, MatNullSpace,
// PetscSection, PetscPartitioner): the
// object is destroyed when the handle goes out of scope or is reset; a handle moves, it does not
// copy. It converts to the raw object, so it is passed to PETSc calls as it is:
//   PetscHandle<Vec> u(problem.create_vector());
//   PH_PETSC(VecCopy(u, v));
//   PH_PETSC(VecDuplicate(u, w.out()));   // out(): for PETSc's create functions
#include <petscis.h>
#include <petscksp.h>
#include <petscmat.h>
#include <petscpartitioner.h>
#include <petscsnes.h>
#include <petscvec.h>

#include <utility>

namespace poroheart {

namespace petsc_detail {
inline PetscErrorCode destroy(Vec* v) { return VecDestroy(v); }
inline PetscErrorCode destroy(Mat* m) { return MatDestroy(m); }
inline PetscErrorCode destroy(KSP* k) { return KSPDestroy(k); }
inline PetscErrorCode destroy(SNES* s) { return SNESDestroy(s); }
inline PetscErrorCode destroy(IS* i) { return ISDestroy(i); }
inline PetscErrorCode destroy(VecScatter* s) { return VecScatterDestroy(s); }
inline PetscErrorCode destroy(MatNullSpace* n) { return MatNullSpaceDestroy(n); }
inline PetscErrorCode destroy(PetscSection* s) { return PetscSectionDestroy(s); }
inline PetscErrorCode destroy(PetscPartitioner* p) { return PetscPartitionerDestroy(p); }
}  // namespace petsc_detail

template <class T>
class PetscHandle {
 public:
  PetscHandle() = default;
  explicit PetscHandle(T object) : object_(object) {}
  ~PetscHandle() { reset(); }
  PetscHandle(PetscHandle&& other) noexcept : object_(std::exchange(other.object_, nullptr)) {}
  PetscHandle& operator=(PetscHandle&& other) noexcept {
    if (this != &other) {
      reset();
      object_ = std::exchange(other.object_, nullptr);
    }
    return *this;
  }
  PetscHandle(const PetscHandle&) = delete;
  PetscHandle& operator=(const PetscHandle&) = delete;

  operator T() const { return object_; }  // NOLINT: used as the raw object in PETSc calls
  T get() const { return object_; }
  // Destroys the object held (if any) and takes `object`.
  void reset(T object = nullptr) {
    if (object_) petsc_detail::destroy(&object_);  // a destructor does not throw
    object_ = object;
  }
  // The address for a PETSc create function, after destroying what was held.
  T* out() {
    reset();
    return &object_;
  }

 private:
  T object_ = nullptr;
};

}  // namespace poroheart
