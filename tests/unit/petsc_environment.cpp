// PETSc (and MPI) for the unit tests that solve something (the fiber Laplace problems): one
// initialisation for the whole test binary, finalised after the last test.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <memory>

#include "core/single_process_mpi.hpp"

namespace {

class PetscEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    single_process_ = std::make_unique<poroheart::SingleProcessMpi>();
    PetscInitializeNoArguments();
  }
  void TearDown() override {
    PetscFinalize();
    single_process_.reset();
  }

 private:
  std::unique_ptr<poroheart::SingleProcessMpi> single_process_;
};

const auto* const kPetsc = ::testing::AddGlobalTestEnvironment(new PetscEnvironment);

}  // namespace
