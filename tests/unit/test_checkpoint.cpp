// Checkpoint files (io/checkpoint): distributed vectors, per-rank arrays and scalars come back
// bit for bit; vectors are stored in their natural order; a half-written checkpoint never
// appears under its final name; a missing dataset or a size mismatch is an InputError naming
// the file.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

#include "core/errors.hpp"
#include "io/checkpoint.hpp"
#include "temp_dir_test.hpp"

using namespace poroheart;
using Checkpoint = poroheart::testing::TempDirTest;

TEST_F(Checkpoint, RoundTripIsExact) {
  Vec v;
  ASSERT_EQ(VecCreateMPI(PETSC_COMM_WORLD, 7, PETSC_DETERMINE, &v), 0);
  for (PetscInt i = 0; i < 7; ++i) VecSetValue(v, i, std::sin(1.0 + i) / 3.0, INSERT_VALUES);
  VecAssemblyBegin(v);
  VecAssemblyEnd(v);
  const std::vector<double> local = {1.0 / 3.0, -2.5e-300, 7.0, M_PI};
  const auto file = checkpoint_path(dir_, 12);
  NaturalOrder reversed, identity;  // value i stored at position 6 - i, or at i
  reversed.size = identity.size = 7;
  for (PetscInt i = 0; i < 7; ++i) {
    reversed.index.push_back(6 - i);
    identity.index.push_back(i);
  }
  {
    CheckpointFile f(file, CheckpointFile::Mode::Write, PETSC_COMM_WORLD);
    f.write("U", v, reversed);
    f.write("history", local);
    f.write("history_empty", std::vector<double>{});
    f.write("t", 0.1 + 0.2);
    EXPECT_FALSE(std::filesystem::exists(file));  // still under the temporary name
    f.commit();
  }
  EXPECT_TRUE(std::filesystem::exists(file));
  EXPECT_EQ(latest_checkpoint(dir_), file);

  Vec w, stored;
  VecDuplicate(v, &w);
  VecDuplicate(v, &stored);
  std::vector<double> back(local.size(), 0.0), empty;
  CheckpointFile f(file, CheckpointFile::Mode::Read, PETSC_COMM_WORLD);
  f.read("U", w, reversed);
  f.read("U", stored, identity);  // the file's own order
  f.read("history", back);
  f.read("history_empty", empty);
  EXPECT_EQ(f.read_scalar("t"), 0.1 + 0.2);
  EXPECT_EQ(back, local);
  const PetscScalar *a, *b, *c;
  VecGetArrayRead(v, &a);
  VecGetArrayRead(w, &b);
  VecGetArrayRead(stored, &c);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(a[i], b[i]);
    EXPECT_EQ(c[i], std::sin(1.0 + (6 - i)) / 3.0);
  }
  VecRestoreArrayRead(v, &a);
  VecRestoreArrayRead(w, &b);
  VecRestoreArrayRead(stored, &c);

  std::vector<double> wrong(3);
  EXPECT_THROW(f.read("history", wrong), InputError);
  EXPECT_THROW(f.read_scalar("dt"), InputError);
  VecDestroy(&v);
  VecDestroy(&w);
  VecDestroy(&stored);
}

TEST_F(Checkpoint, MissingFileIsInputError) {
  EXPECT_THROW(CheckpointFile(dir_ / "checkpoint_000001.h5", CheckpointFile::Mode::Read, PETSC_COMM_WORLD), InputError);
  EXPECT_TRUE(latest_checkpoint(dir_).empty());
}

// Pruning keeps the newest checkpoints by step number (also those of a stop between the periodic
// ones), and leaves other files alone.
TEST_F(Checkpoint, PruneKeepsTheNewest) {
  for (int step : {25, 50, 63, 75, 100}) std::ofstream(checkpoint_path(dir_, step)) << "x";
  std::ofstream(dir_ / "probes.csv") << "time\n";
  prune_checkpoints(dir_, 2, PETSC_COMM_WORLD);
  EXPECT_FALSE(std::filesystem::exists(checkpoint_path(dir_, 63)));
  EXPECT_TRUE(std::filesystem::exists(checkpoint_path(dir_, 75)));
  EXPECT_TRUE(std::filesystem::exists(checkpoint_path(dir_, 100)));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "probes.csv"));
  EXPECT_EQ(latest_checkpoint(dir_), checkpoint_path(dir_, 100));
}
