#include "io/checkpoint.hpp"

#include <mpi.h>
#include <petscviewerhdf5.h>

#include <algorithm>
#include <cstdio>
#include <regex>
#include <stdexcept>

#include "core/collectively.hpp"
#include "core/errors.hpp"
#include "core/petsc_error.hpp"
#include "core/petsc_handle.hpp"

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
  if (mode == Mode::Write) write("mpi_ranks", static_cast<double>(ranks_));
}

int CheckpointFile::written_ranks() { return static_cast<int>(read_scalar("mpi_ranks")); }

CheckpointFile::~CheckpointFile() { PetscViewerDestroy(&viewer_); }

void CheckpointFile::write_vector(const std::string& name, Vec v) {
  PetscInt n;
  check(VecGetSize(v, &n), tmp_);
  write(name + "_size", static_cast<double>(n));
  if (n == 0) return;  // HDF5 has no empty datasets here
  check(PetscObjectSetName(reinterpret_cast<PetscObject>(v), name.c_str()), tmp_);
  check(VecView(v, viewer_), tmp_);
}

// The scatter between this rank's values (x, in local order) and the natural-order vector.
PetscHandle<VecScatter> CheckpointFile::to_natural(Vec x, Vec natural, const NaturalOrder& order) const {
  PetscInt first, n;
  check(VecGetOwnershipRange(x, &first, nullptr), file_);
  check(VecGetLocalSize(x, &n), file_);
  if (static_cast<std::size_t>(n) != order.index.size())
    throw std::logic_error("checkpoint: " + std::to_string(n) + " values but " + std::to_string(order.index.size()) +
                           " natural positions");
  PetscHandle<IS> from, to;
  check(ISCreateStride(comm_, n, first, 1, from.out()), file_);
  check(ISCreateGeneral(comm_, n, order.index.data(), PETSC_USE_POINTER, to.out()), file_);
  PetscHandle<VecScatter> scatter;
  check(VecScatterCreate(x, from, natural, to, scatter.out()), file_);
  return scatter;
}

void CheckpointFile::write(const std::string& name, Vec v, const NaturalOrder& order) {
  PetscHandle<Vec> natural;
  check(VecCreateMPI(comm_, PETSC_DECIDE, order.size, natural.out()), tmp_);
  check(VecZeroEntries(natural), tmp_);
  const PetscHandle<VecScatter> scatter = to_natural(v, natural, order);
  check(VecScatterBegin(scatter, v, natural, INSERT_VALUES, SCATTER_FORWARD), tmp_);
  check(VecScatterEnd(scatter, v, natural, INSERT_VALUES, SCATTER_FORWARD), tmp_);
  write_vector(name, natural);
}

void CheckpointFile::write(const std::string& name, const std::vector<double>& local, const NaturalOrder& order) {
  PetscHandle<Vec> v;
  check(VecCreateMPIWithArray(comm_, 1, static_cast<PetscInt>(local.size()), PETSC_DECIDE, local.data(), v.out()),
        tmp_);
  write(name, v, order);
}

void CheckpointFile::write(const std::string& name, const std::vector<double>& local) {
  PetscHandle<Vec> v;
  check(VecCreateMPIWithArray(comm_, 1, static_cast<PetscInt>(local.size()), PETSC_DECIDE, local.data(), v.out()),
        tmp_);
  write_vector(name, v);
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

void CheckpointFile::read_vector(const std::string& name, Vec v) {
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

void CheckpointFile::read(const std::string& name, Vec v, const NaturalOrder& order) {
  PetscHandle<Vec> natural;
  check(VecCreateMPI(comm_, PETSC_DECIDE, order.size, natural.out()), file_);
  read_vector(name, natural);
  const PetscHandle<VecScatter> scatter = to_natural(v, natural, order);
  check(VecScatterBegin(scatter, natural, v, INSERT_VALUES, SCATTER_REVERSE), file_);
  check(VecScatterEnd(scatter, natural, v, INSERT_VALUES, SCATTER_REVERSE), file_);
}

// VecLoad may swap a vector's storage, so the values are loaded into a vector of their own and
// copied out.
void CheckpointFile::read(const std::string& name, std::vector<double>& local, const NaturalOrder& order) {
  PetscHandle<Vec> v;
  check(VecCreateMPI(comm_, static_cast<PetscInt>(local.size()), PETSC_DETERMINE, v.out()), file_);
  read(name, v, order);
  const PetscScalar* a;
  check(VecGetArrayRead(v, &a), file_);
  std::copy(a, a + local.size(), local.begin());
  check(VecRestoreArrayRead(v, &a), file_);
}

void CheckpointFile::read(const std::string& name, std::vector<double>& local) {
  PetscHandle<Vec> v;
  check(VecCreateMPI(comm_, static_cast<PetscInt>(local.size()), PETSC_DETERMINE, v.out()), file_);
  read_vector(name, v);
  const PetscScalar* a;
  check(VecGetArrayRead(v, &a), file_);
  std::copy(a, a + local.size(), local.begin());
  check(VecRestoreArrayRead(v, &a), file_);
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

void CheckpointState::entry(const std::string& name, Vec v, const NaturalOrder& order) {
  if (reading_) {
    file_.read(name, v, order);
  } else {
    file_.write(name, v, order);
  }
}

void CheckpointState::entry(const std::string& name, std::vector<double>& local, const NaturalOrder& order) {
  if (reading_) {
    file_.read(name, local, order);
  } else {
    file_.write(name, local, order);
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
