#pragma once
// Checkpoints for restart (DESIGN.md: HDF5, not VTK): one HDF5 file per checkpoint, written by all
// ranks together through PETSc's HDF5 viewer. It holds named distributed vectors (the solution
// and its rates), per-rank arrays of point history (written as one distributed dataset, so a
// restart needs the same rank count and partition) and scalars (time, step, step size, ...).
// A file is written to "<file>.tmp" and renamed when complete, so a killed run leaves either the
// previous checkpoint or the new one, never half of one.
#include <petscvec.h>
#include <petscviewer.h>

#include <filesystem>
#include <string>
#include <vector>

namespace poroheart {

class CheckpointFile {
 public:
  enum class Mode { Write, Read };
  // Collective over comm. Read: InputError if the file cannot be opened or was written by another
  // number of ranks.
  CheckpointFile(std::filesystem::path file, Mode mode, MPI_Comm comm);
  ~CheckpointFile();
  CheckpointFile(const CheckpointFile&) = delete;
  CheckpointFile& operator=(const CheckpointFile&) = delete;

  void write(const std::string& name, Vec v);
  void write(const std::string& name, const std::vector<double>& local);  // this rank's part
  void write(const std::string& name, double value);
  // Reads into v (same layout as written); InputError if the dataset is missing.
  void read(const std::string& name, Vec v);
  void read(const std::string& name, std::vector<double>& local);  // sized as when written
  double read_scalar(const std::string& name);
  bool has(const std::string& scalar_name);  // whether the file holds this scalar
  // Write mode: closes the file and renames it into place (collective).
  void commit();

 private:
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
  void entry(const std::string& name, Vec v);                         // a distributed vector
  void entry(const std::string& name, std::vector<double>& local);    // this rank's part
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
