#include "io/checkpoint.hpp"

#include <mpi.h>
#include <petscviewerhdf5.h>

#include <algorithm>
#include <cstdio>
#include <regex>

#include "core/collectively.hpp"
#include "core/errors.hpp"
#include "core/petsc_error.hpp"

namespace poroheart {
namespace {

void check(PetscErrorCode ierr, const std::filesystem::path& file) {
  if (ierr) throw InputError(file.string() + ": HDF5 checkpoint error: " + petsc_message(ierr));
}

}  // namespace

CheckpointFile::CheckpointFile(std::filesystem::path file, Mode mode, MPI_Comm comm)
    : file_(std::move(file)), tmp_(file_.string() + ".tmp"), mode_(mode), comm_(comm) {
  MPI_Comm_size(comm, &ranks_);
  if (mode == Mode::Read && !std::filesystem::exists(file_))
    throw InputError(file_.string() + ": no such checkpoint file");
  PetscErrorCode ierr = PetscViewerHDF5Open(comm_, (mode == Mode::Write ? tmp_ : file_).c_str(),
                                            mode == Mode::Write ? FILE_MODE_WRITE : FILE_MODE_READ, &viewer_);
  if (ierr) throw InputError((mode == Mode::Write ? tmp_ : file_).string() + ": cannot open the checkpoint file");
  if (mode == Mode::Write) {
    write("mpi_ranks", static_cast<double>(ranks_));
  } else if (static_cast<int>(read_scalar("mpi_ranks")) != ranks_) {
    throw InputError(file_.string() + ": written by " + std::to_string(static_cast<int>(read_scalar("mpi_ranks"))) +
                     " MPI ranks; restart it with the same number (this run has " + std::to_string(ranks_) + ")");
  }
}

CheckpointFile::~CheckpointFile() { PetscViewerDestroy(&viewer_); }

void CheckpointFile::write(const std::string& name, Vec v) {
  PetscInt n;
  check(VecGetSize(v, &n), tmp_);
  write(name + "_size", static_cast<double>(n));
  if (n == 0) return;  // HDF5 has no empty datasets here
  check(PetscObjectSetName(reinterpret_cast<PetscObject>(v), name.c_str()), tmp_);
  check(VecView(v, viewer_), tmp_);
}

void CheckpointFile::write(const std::string& name, const std::vector<double>& local) {
  Vec v;
  check(VecCreateMPIWithArray(comm_, 1, static_cast<PetscInt>(local.size()), PETSC_DECIDE, local.data(), &v),
        tmp_);
  write(name, v);
  VecDestroy(&v);
}

void CheckpointFile::write(const std::string& name, double value) {
  check(PetscViewerHDF5WriteAttribute(viewer_, "/", name.c_str(), PETSC_DOUBLE, &value), tmp_);
}

double CheckpointFile::read_scalar(const std::string& name) {
  if (!has(name)) throw InputError(file_.string() + ": the checkpoint has no '" + name + "' (not written by this version?)");
  double value = 0.0;
  check(PetscViewerHDF5ReadAttribute(viewer_, "/", name.c_str(), PETSC_DOUBLE, nullptr, &value), file_);
  return value;
}

bool CheckpointFile::has(const std::string& scalar_name) {
  PetscBool has = PETSC_FALSE;
  check(PetscViewerHDF5HasAttribute(viewer_, "/", scalar_name.c_str(), &has), file_);
  return has;
}

void CheckpointFile::read(const std::string& name, Vec v) {
  PetscInt n;
  check(VecGetSize(v, &n), file_);
  if (static_cast<PetscInt>(read_scalar(name + "_size")) != n)
    throw InputError(file_.string() + ": '" + name + "' has " + std::to_string(static_cast<long>(read_scalar(name + "_size"))) +
                     " entries, this scene " + std::to_string(static_cast<long>(n)) +
                     " (a different mesh or config than the checkpointed run?)");
  if (n == 0) return;
  check(PetscObjectSetName(reinterpret_cast<PetscObject>(v), name.c_str()), file_);
  check(VecLoad(v, viewer_), file_);
}

void CheckpointFile::read(const std::string& name, std::vector<double>& local) {
  // VecLoad may swap a vector's storage, so load into a vector of its own and copy out.
  Vec v;
  check(VecCreateMPI(comm_, static_cast<PetscInt>(local.size()), PETSC_DETERMINE, &v), file_);
  read(name, v);
  const PetscScalar* a;
  check(VecGetArrayRead(v, &a), file_);
  std::copy(a, a + local.size(), local.begin());
  check(VecRestoreArrayRead(v, &a), file_);
  VecDestroy(&v);
}

void CheckpointFile::commit() {
  check(PetscViewerDestroy(&viewer_), tmp_);
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  collectively(comm_, [&] {  // rank 0 renames
    std::error_code ec;
    if (rank == 0) std::filesystem::rename(tmp_, file_, ec);
    if (ec) throw InputError(file_.string() + ": cannot rename the checkpoint into place (" + ec.message() + ")");
  });
}

std::filesystem::path checkpoint_path(const std::filesystem::path& directory, int step) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%06d.h5", step);
  return directory / name;
}

namespace {

// The checkpoints of `directory` by step, oldest first.
std::vector<std::pair<int, std::filesystem::path>> checkpoints(const std::filesystem::path& directory) {
  std::vector<std::pair<int, std::filesystem::path>> found;
  std::error_code ec;
  const std::regex pattern(R"(checkpoint_(\d+)\.h5)");
  for (const auto& e : std::filesystem::directory_iterator(directory, ec)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (std::regex_match(name, m, pattern)) found.emplace_back(std::stoi(m[1]), e.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

void CheckpointState::entry(const std::string& name, Vec v) {
  if (reading_) {
    file_.read(name, v);
  } else {
    file_.write(name, v);
  }
}

void CheckpointState::entry(const std::string& name, std::vector<double>& local) {
  if (reading_) {
    file_.read(name, local);
  } else {
    file_.write(name, local);
  }
}

void CheckpointState::entry(const std::string& name, double& value) {
  if (reading_) {
    value = file_.read_scalar(name);
  } else {
    file_.write(name, value);
  }
}

void CheckpointState::entry(const std::string& name, int& value) {
  double v = value;
  entry(name, v);
  value = static_cast<int>(v);
}

std::filesystem::path latest_checkpoint(const std::filesystem::path& directory) {
  const auto found = checkpoints(directory);
  return found.empty() ? std::filesystem::path() : found.back().second;
}

void prune_checkpoints(const std::filesystem::path& directory, int keep, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0) return;
  const auto found = checkpoints(directory);
  for (std::size_t i = 0; i + static_cast<std::size_t>(keep) < found.size(); ++i) {
    std::error_code ignore;
    std::filesystem::remove(found[i].second, ignore);
  }
}

}  // namespace poroheart
