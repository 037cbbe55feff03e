#pragma once
// Checkpoints for restart (DESIGN.md: HDF5, not VTK): one HDF5 file per checkpoint, written by all
// ranks together through PETSc's HDF5 viewer. It holds named distributed data (the solution and
// its rates, point history) and scalars (time, step, step size, ...). Distributed data is stored
// in its natural order (by node or cell id of the mesh file, not by rank), so a checkpoint
// written on N ranks restarts on any number of ranks.
// A file is written to "<file>.tmp" and renamed when complete, so a killed run leaves either the
// previous checkpoint or the new one, never half of one.
#include <petscvec.h>
#include <petscviewer.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/petsc_handle.hpp"

namespace poroheart {

// Where this rank's values of a distributed entry sit in the order that does not depend on the
// partition: index[i] is the natural position of this rank's i-th value (e.g. node id x width +
// component), size the number of positions over all ranks.
struct NaturalOrder {
  std::vector<PetscInt> index;
  PetscInt size = 0;
};

class CheckpointFile {
 public:
  enum class Mode { Write, Read };
  // Collective over comm. Read: InputError if the file cannot be opened.
  CheckpointFile(std::filesystem::path file, Mode mode, MPI_Comm comm);
  ~CheckpointFile();
  CheckpointFile(const CheckpointFile&) = delete;
  CheckpointFile& operator=(const CheckpointFile&) = delete;

  // A distributed vector (its owned entries) or this rank's values, in natural order.
  void write(const std::string& name, Vec v, const NaturalOrder& order);
  void write(const std::string& name, const std::vector<double>& local, const NaturalOrder& order);
  // This rank's values as they are (what only a restart on the same ranks and partition reads).
  void write(const std::string& name, const std::vector<double>& local);
  void write(const std::string& name, double value);
  // Reads back what write stored; InputError if the dataset is missing or has another size.
  void read(const std::string& name, Vec v, const NaturalOrder& order);
  void read(const std::string& name, std::vector<double>& local, const NaturalOrder& order);
  void read(const std::string& name, std::vector<double>& local);  // sized as when written
  double read_scalar(const std::string& name);
  bool has(const std::string& scalar_name);  // whether the file holds this scalar
  int written_ranks();                       // how many ranks wrote it
  // Write mode: closes the file and renames it into place (collective).
  void commit();

 private:
  void write_vector(const std::string& name, Vec v);
  void read_vector(const std::string& name, Vec v);  // same size as written
  PetscHandle<VecScatter> to_natural(Vec x, Vec natural, const NaturalOrder& order) const;
  std::filesystem::path file_, tmp_;
  Mode mode_;
  MPI_Comm comm_;
  int ranks_ = 1;
  PetscViewer viewer_ = nullptr;
};

// One list of a stage's state for both directions: each entry is named once, and written to a
// checkpoint or read back from one on restart, so that the two cannot disagree. `t` is the
// checkpoint's time (what a stage needs to rebuild derived values on reading); `at_stop` marks a
// checkpoint written because the run stops (it may hold more, e.g. a kept Jacobian).
class CheckpointState {
 public:
  CheckpointState(CheckpointFile& file, bool reading, double t, bool at_stop = false)
      : file_(file), reading_(reading), t_(t), at_stop_(at_stop) {}
  bool reading() const { return reading_; }
  bool at_stop() const { return at_stop_; }
  double t() const { return t_; }
  CheckpointFile& file() { return file_; }
  void entry(const std::string& name, Vec v, const NaturalOrder& order);                   // a distributed vector
  void entry(const std::string& name, std::vector<double>& local, const NaturalOrder& order);  // this rank's part
  void entry(const std::string& name, double& value);
  void entry(const std::string& name, int& value);

 private:
  CheckpointFile& file_;
  bool reading_;
  double t_;
  bool at_stop_;
};

// The newest checkpoint in `directory` (checkpoint_<step>.h5), or an empty path if none.
std::filesystem::path latest_checkpoint(const std::filesystem::path& directory);
// checkpoint_<step>.h5 in `directory`.
std::filesystem::path checkpoint_path(const std::filesystem::path& directory, int step);
// Removes all but the newest `keep` checkpoints of `directory` (rank 0 removes; call it on every
// rank of comm after a checkpoint's commit).
void prune_checkpoints(const std::filesystem::path& directory, int keep, MPI_Comm comm);

}  // namespace poroheart
