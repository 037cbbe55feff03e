// Fiber frames at mesh nodes from a DTI volume (NIfTI). See dti_import.hpp for the method and
// its sources. Steps: read the image(s) -> map each node into voxel space -> sample (log-Euclidean
// or nearest) -> fill nodes without data from their neighbours -> make signs consistent.
#include "fibers/dti_import.hpp"

#include "core/collectively.hpp"
#include "core/errors.hpp"
#include "core/vtk_quiet.hpp"
#include "mesh/node_exchange.hpp"

#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <system_error>
#include <unordered_map>
#include <vector>

namespace poroheart {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Reading a NIfTI volume with VTK.
//
// vtkNIFTIImageReader returns the voxels as a vtkImageData with origin 0 and spacing = pixdim,
// plus a 4x4 matrix M (sform or qform) such that, for VTK point index (I, J, K),
//   world = M * (I*spacing[0] + origin[0], J*spacing[1] + origin[1], K*spacing[2] + origin[2], 1).
// When the file's slice order is left-handed (qform qfac = -1, or an sform with negative
// determinant and no qform) VTK reverses the slices (K = nk - 1 - k) and adjusts M to match, so
// the formula above stays right; GetQFac() < 0 tells that this happened. (VTK documentation of
// vtkNIFTIImageReader::GetQFormMatrix / GetSFormMatrix / GetQFac, and the comment in
// vtkNIFTIImageReader::RequestInformation.) The test FiberImport.HandWrittenNiftiSformAndQfac
// checks this against headers written byte by byte from the NIfTI-1 definition.
struct Volume {
  std::string path;
  std::array<int, 3> dims{};
  int components = 0;
  vtkSmartPointer<vtkDataArray> values;
  double slope = 1.0, intercept = 0.0;  // NIfTI scl_slope / scl_inter (VTK does not apply them)
  Eigen::Matrix4d index_to_world = Eigen::Matrix4d::Identity();
  Eigen::Matrix3d file_axes = Eigen::Matrix3d::Identity();  // world step per mm along file axes i, j, k

  std::int64_t voxel(int i, int j, int k) const {
    return i + static_cast<std::int64_t>(dims[0]) * (j + static_cast<std::int64_t>(dims[1]) * k);
  }
  double value(std::int64_t voxel, int c) const { return slope * values->GetComponent(voxel, c) + intercept; }
  std::string size_str() const {
    return std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]);
  }
};

void require_file(const fs::path& file, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(at_location(file.string(), 0, what + " not found"));
  if (fs::is_directory(file, ec)) throw InputError(at_location(file.string(), 0, what + " is a directory, not a file"));
}

Volume read_volume(const fs::path& file, const std::string& what) {
  Volume vol;
  vol.path = file.string();
  require_file(file, what);
  vtkNew<vtkNIFTIImageReader> reader;
  VtkQuiet quiet;
  if (!reader->CanReadFile(vol.path.c_str()))
    throw InputError(
        at_location(vol.path, 0, "not a NIfTI file; the " + what + " must be NIfTI-1 or NIfTI-2 (.nii or .nii.gz)"));
  reader->SetFileName(vol.path.c_str());
  reader->TimeAsVectorOn();  // a 4D image with 6 volumes (FSL's tensor layout) -> 6 components
  int ok = 0;
  try {
    ok = reader->GetExecutive()->Update();
  } catch (const std::exception& e) {
    throw InputError(at_location(vol.path, 0, "cannot read the " + what + " (" + e.what() + ")"));
  }
  vtkImageData* img = reader->GetOutput();
  if (!ok || reader->GetErrorCode() != 0 || !img || !img->GetPointData()->GetScalars())
    throw InputError(at_location(vol.path, 0, "cannot read the " + what + ": corrupt or truncated NIfTI file"));

  img->GetDimensions(vol.dims.data());
  vol.values = img->GetPointData()->GetScalars();
  vol.components = vol.values->GetNumberOfComponents();
  if (vol.values->GetNumberOfTuples() != static_cast<vtkIdType>(vol.dims[0]) * vol.dims[1] * vol.dims[2])
    throw InputError(at_location(vol.path, 0, "cannot read the " + what + ": data size does not match the header"));
  if (reader->GetRescaleSlope() != 0.0) {  // scl_slope = 0 means "no scaling" (NIfTI-1)
    vol.slope = reader->GetRescaleSlope();
    vol.intercept = reader->GetRescaleIntercept();
  }

  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();  // no sform, no qform: world = pixdim * index
  vtkMatrix4x4* m = reader->GetSFormMatrix() ? reader->GetSFormMatrix() : reader->GetQFormMatrix();
  if (m)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) M(r, c) = m->GetElement(r, c);
  double spacing[3], origin[3];
  img->GetSpacing(spacing);
  img->GetOrigin(origin);
  Eigen::Matrix4d S = Eigen::Matrix4d::Identity();  // VTK index -> VTK data coordinates
  for (int d = 0; d < 3; ++d) {
    S(d, d) = spacing[d];
    S(d, 3) = origin[d];
  }
  vol.index_to_world = M * S;
  vol.file_axes = M.topLeftCorner<3, 3>();
  if (reader->GetQFac() < 0) vol.file_axes.col(2) *= -1.0;  // VTK's K runs against the file's k
  return vol;
}

std::string box_str(const Eigen::AlignedBox3d& b) {
  std::ostringstream os;
  os.precision(5);
  os << "[" << b.min().x() << ", " << b.max().x() << "] x [" << b.min().y() << ", " << b.max().y() << "] x ["
     << b.min().z() << ", " << b.max().z() << "]";
  return os.str();
}

// ---------------------------------------------------------------------------------------------
// Per-voxel data, decoded lazily (only voxels around mesh nodes are ever looked at).
struct VoxelData {
  bool valid = false;
  Mat3 log_tensor = Mat3::Zero();  // Tensor images: log(D)
  Vec3 vector = Vec3::Zero();      // Vector images
};

class Sampler {
 public:
  Sampler(const Volume& img, const Volume* fa, const DtiOptions& opt) : img_(img), fa_(fa), opt_(opt) {}

  enum class Result { Valid, Outside, Masked };

  // Fiber and sheet (s = 0 for vector images) in the image's component frame at continuous
  // VTK index c.
  Result sample(const Vec3& c, Vec3& f, Vec3& s) {
    for (int d = 0; d < 3; ++d)  // inside the outer voxels' faces
      if (!(c[d] >= -0.5 - 1e-9 && c[d] <= img_.dims[d] - 0.5 + 1e-9)) return Result::Outside;
    const bool tensor = opt_.kind == DtiOptions::Tensor;

    if (opt_.interpolation == DtiOptions::Nearest) {
      std::array<int, 3> i{};
      for (int d = 0; d < 3; ++d) i[d] = std::clamp(static_cast<int>(std::lround(c[d])), 0, img_.dims[d] - 1);
      const VoxelData& v = at(img_.voxel(i[0], i[1], i[2]));
      if (v.valid) {
        if (tensor) return eigen_directions(v.log_tensor, f, s);
        f = v.vector.normalized();
        s = Vec3::Zero();
        return Result::Valid;
      }
      // At the edge of the mask (mesh surfaces): the closest valid voxel of the 8 around c.
    }

    // Trilinear weights of the 8 voxels around c (clamped at the border), invalid ones dropped.
    std::array<std::pair<double, const VoxelData*>, 8> nb{};
    int count = 0;
    double total = 0.0;
    int heaviest = -1;
    std::array<int, 3> i0{};
    Vec3 t;
    for (int d = 0; d < 3; ++d) {
      i0[d] = static_cast<int>(std::floor(c[d]));
      t[d] = c[d] - i0[d];
    }
    for (int corner = 0; corner < 8; ++corner) {
      double w = 1.0;
      std::array<int, 3> i{};
      for (int d = 0; d < 3; ++d) {
        const int bit = (corner >> d) & 1;
        w *= bit ? t[d] : 1.0 - t[d];
        i[d] = std::clamp(i0[d] + bit, 0, img_.dims[d] - 1);
      }
      if (w <= 0.0) continue;
      const VoxelData& v = at(img_.voxel(i[0], i[1], i[2]));
      if (!v.valid) continue;
      nb[count] = {w, &v};
      if (heaviest < 0 || w > nb[heaviest].first) heaviest = count;
      ++count;
      total += w;
    }
    if (count == 0 || total < 1e-9) return Result::Masked;
    if (opt_.interpolation == DtiOptions::Nearest) {
      const VoxelData& v = *nb[heaviest].second;
      if (tensor) return eigen_directions(v.log_tensor, f, s);
      f = v.vector.normalized();
      s = Vec3::Zero();
      return Result::Valid;
    }

    if (tensor) {  // log-Euclidean mean; exp(L) has the eigenvectors of L, in the same order
      Mat3 L = Mat3::Zero();
      for (int k = 0; k < count; ++k) L += nb[k].first * nb[k].second->log_tensor;
      return eigen_directions(L / total, f, s);
    }
    const Vec3& ref = nb[heaviest].second->vector;
    Vec3 v = Vec3::Zero();
    for (int k = 0; k < count; ++k) {
      const Vec3& vk = nb[k].second->vector;
      v += nb[k].first * (vk.dot(ref) < 0.0 ? -vk : vk);
    }
    if (!(v.norm() > 1e-12 * total * ref.norm())) return Result::Masked;
    f = v.normalized();
    s = Vec3::Zero();
    return Result::Valid;
  }

 private:
  static Result eigen_directions(const Mat3& L, Vec3& f, Vec3& s) {
    Eigen::SelfAdjointEigenSolver<Mat3> es(L);  // eigenvalues ascending
    f = es.eigenvectors().col(2);
    s = es.eigenvectors().col(1);
    return Result::Valid;
  }

  const VoxelData& at(std::int64_t voxel) {
    auto it = cache_.find(voxel);
    if (it != cache_.end()) return it->second;
    return cache_.emplace(voxel, decode(voxel)).first->second;
  }

  VoxelData decode(std::int64_t voxel) const {
    VoxelData out;
    double fa = -1.0;  // < 0: not known from an FA image
    if (fa_) {
      fa = fa_->value(voxel, 0);
      if (!std::isfinite(fa)) return out;
    }
    if (opt_.kind == DtiOptions::Tensor) {
      double d[6];  // FSL dtifit order: Dxx Dxy Dxz Dyy Dyz Dzz
      for (int c = 0; c < 6; ++c) d[c] = img_.value(voxel, c);
      Mat3 D;
      D << d[0], d[1], d[2], d[1], d[3], d[4], d[2], d[4], d[5];
      if (!D.allFinite() || D.isZero(0.0)) return out;
      Eigen::SelfAdjointEigenSolver<Mat3> es(D);
      const Vec3 lam = es.eigenvalues();
      if (!(lam[0] > 1e-12 * std::abs(lam[2]))) return out;  // not positive definite
      if (!fa_) {  // FA = sqrt(3/2) |lam - mean| / |lam| (Basser & Pierpaoli 1996)
        const double mean = lam.mean();
        fa = std::sqrt(1.5) * (lam.array() - mean).matrix().norm() / lam.norm();
      }
      if (fa < opt_.fa_min) return out;
      out.log_tensor = es.eigenvectors() * lam.array().log().matrix().asDiagonal() * es.eigenvectors().transpose();
    } else {
      const Vec3 v(img_.value(voxel, 0), img_.value(voxel, 1), img_.value(voxel, 2));
      if (!v.allFinite() || !(v.norm() > 0.0)) return out;
      if (fa_ && fa < opt_.fa_min) return out;
      out.vector = v;
    }
    out.valid = true;
    return out;
  }

  const Volume& img_;
  const Volume* fa_;
  const DtiOptions& opt_;
  std::unordered_map<std::int64_t, VoxelData> cache_;
};

// ---------------------------------------------------------------------------------------------
// The node graph: nodes are neighbours when they share a cell (CSR arrays).
struct NodeGraph {
  std::vector<std::int64_t> offsets, adj;
  std::span<const std::int64_t> of(std::size_t i) const {
    return {adj.data() + offsets[i], static_cast<std::size_t>(offsets[i + 1] - offsets[i])};
  }
};

NodeGraph node_graph(const Mesh& mesh) {
  const std::size_t nn = mesh.X.size(), nc = mesh.cells.size();
  // Node -> cells first, then each node's neighbours = the nodes of its cells.
  std::vector<std::int64_t> cell_off(nn + 1, 0), cells;
  for (std::size_t c = 0; c < nc; ++c)
    for (auto v : mesh.cells.cell(c)) ++cell_off[static_cast<std::size_t>(v) + 1];
  for (std::size_t i = 0; i < nn; ++i) cell_off[i + 1] += cell_off[i];
  cells.resize(static_cast<std::size_t>(cell_off[nn]));
  std::vector<std::int64_t> fill(cell_off.begin(), cell_off.end() - 1);
  for (std::size_t c = 0; c < nc; ++c)
    for (auto v : mesh.cells.cell(c)) cells[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = c;

  NodeGraph g;
  g.offsets.assign(1, 0);
  std::vector<std::int64_t> nb;
  for (std::size_t i = 0; i < nn; ++i) {
    nb.clear();
    for (auto k = cell_off[i]; k < cell_off[i + 1]; ++k)
      for (auto v : mesh.cells.cell(static_cast<std::size_t>(cells[static_cast<std::size_t>(k)])))
        if (static_cast<std::size_t>(v) != i) nb.push_back(v);
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    g.adj.insert(g.adj.end(), nb.begin(), nb.end());
    g.offsets.push_back(static_cast<std::int64_t>(g.adj.size()));
  }
  return g;
}

// Mean frame of the `known` neighbours of node i, each neighbour's f and s sign-aligned with
// `ref` (fibers are axial). False when no neighbour is known.
bool neighbour_mean(const NodeGraph& g, std::size_t i, const std::vector<FiberFrame>& frames,
                    const std::vector<char>& known, const FiberFrame* ref, FiberFrame& out) {
  Vec3 f = Vec3::Zero(), s = Vec3::Zero();
  int count = 0;
  for (auto j : g.of(i)) {
    if (!known[static_cast<std::size_t>(j)]) continue;
    const FiberFrame& fj = frames[static_cast<std::size_t>(j)];
    if (!ref) ref = &fj;
    f += fj.f.dot(ref->f) < 0.0 ? -fj.f : fj.f;
    s += fj.s.dot(ref->s) < 0.0 ? -fj.s : fj.s;
    ++count;
  }
  if (count == 0) return false;
  if (f.norm() < 1e-8 * count) f = ref->f;  // neighbours cancel (e.g. a 90 degree split): keep one
  out = orthonormal_frame(f, s);
  return true;
}

// The frames (and flags) of every copy of a node from its owner.
void frames_to_copies(const NodeExchange& exchange, std::vector<FiberFrame>& frames) {
  std::vector<double> v(9 * frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      v[9 * i + k] = frames[i].f[k];
      v[9 * i + 3 + k] = frames[i].s[k];
      v[9 * i + 6 + k] = frames[i].n[k];
    }
  exchange.to_copies(v, 9);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].f = Vec3(v[9 * i], v[9 * i + 1], v[9 * i + 2]);
    frames[i].s = Vec3(v[9 * i + 3], v[9 * i + 4], v[9 * i + 5]);
    frames[i].n = Vec3(v[9 * i + 6], v[9 * i + 7], v[9 * i + 8]);
  }
}

void flags_to_copies(const NodeExchange& exchange, std::vector<char>& flags) {
  std::vector<double> v(flags.begin(), flags.end());
  exchange.to_copies(v);
  for (std::size_t i = 0; i < flags.size(); ++i) flags[i] = v[i] != 0.0;
}

// Fills nodes that are not `known` from their neighbours: a front grows from the valid nodes
// (each new node the mean of its known neighbours), then a few Jacobi sweeps average the filled
// nodes over all their neighbours (valid nodes stay fixed). Each rank fills the nodes it owns
// (all their neighbours are in its part) and the copies follow after every round, so the result
// does not depend on the partition. Returns the owned nodes that could not be reached (a part of
// the mesh without any valid node).
std::vector<std::size_t> fill_from_neighbours(const NodeGraph& g, const Mesh& mesh, const NodeExchange& exchange,
                                              MPI_Comm comm, std::vector<FiberFrame>& frames, std::vector<char> known) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::vector<std::size_t> todo, filled;
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (!known[i] && mesh.node_owner[i] == rank) todo.push_back(i);
  std::vector<std::pair<std::size_t, FiberFrame>> ready;
  for (;;) {
    ready.clear();
    std::vector<std::size_t> rest;
    for (std::size_t i : todo) {
      FiberFrame fr;
      if (neighbour_mean(g, i, frames, known, nullptr, fr))
        ready.emplace_back(i, fr);
      else
        rest.push_back(i);
    }
    int any = !ready.empty();
    MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_LOR, comm);
    if (!any) break;
    for (const auto& [i, fr] : ready) {
      frames[i] = fr;
      known[i] = 1;
      filled.push_back(i);
    }
    frames_to_copies(exchange, frames);
    flags_to_copies(exchange, known);
    todo.swap(rest);
  }
  int any_filled = !filled.empty();
  MPI_Allreduce(MPI_IN_PLACE, &any_filled, 1, MPI_INT, MPI_LOR, comm);
  const std::vector<char> all(frames.size(), 1);
  for (int sweep = 0; sweep < 50 && any_filled; ++sweep) {
    double change = 0.0;
    std::vector<FiberFrame> next(filled.size());
    for (std::size_t k = 0; k < filled.size(); ++k) {
      const FiberFrame& cur = frames[filled[k]];
      if (!neighbour_mean(g, filled[k], frames, all, &cur, next[k])) next[k] = cur;
      const Vec3 f = next[k].f.dot(cur.f) < 0.0 ? -next[k].f : next[k].f;
      change = std::max(change, (f - cur.f).norm());
    }
    for (std::size_t k = 0; k < filled.size(); ++k) frames[filled[k]] = next[k];
    frames_to_copies(exchange, frames);
    MPI_Allreduce(MPI_IN_PLACE, &change, 1, MPI_DOUBLE, MPI_MAX, comm);
    if (change < 1e-4) break;
  }
  return todo;
}

// Level by level from a root (the lowest node id not yet reached, one per connected part of the
// mesh): each node reached in a level flips its f and s to point along those of its neighbour
// with the lowest id among the nodes reached before. Fibers are axial, so only the look of the
// field depends on it; levels and ids make it the same on any number of ranks (each rank sets
// its owned nodes, copies follow after every level).
void make_signs_consistent(const NodeGraph& g, const Mesh& mesh, const NodeExchange& exchange, MPI_Comm comm,
                           std::vector<FiberFrame>& frames) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::size_t n = frames.size();
  std::vector<char> seen(n, 0);
  std::vector<std::pair<std::size_t, FiberFrame>> level;
  for (;;) {
    long long root = std::numeric_limits<long long>::max();
    for (std::size_t i = 0; i < n; ++i)
      if (!seen[i] && mesh.node_owner[i] == rank) root = std::min(root, static_cast<long long>(mesh.global_node[i]));
    MPI_Allreduce(MPI_IN_PLACE, &root, 1, MPI_LONG_LONG, MPI_MIN, comm);
    if (root == std::numeric_limits<long long>::max()) return;
    for (std::size_t i = 0; i < n; ++i)
      if (mesh.global_node[i] == root) seen[i] = 1;
    for (;;) {
      level.clear();
      for (std::size_t i = 0; i < n; ++i) {
        if (seen[i] || mesh.node_owner[i] != rank) continue;
        std::int64_t from = -1;
        for (auto j : g.of(i))
          if (seen[static_cast<std::size_t>(j)] && (from < 0 || mesh.global_node[j] < mesh.global_node[from])) from = j;
        if (from < 0) continue;
        FiberFrame fi = frames[i];
        const FiberFrame& ff = frames[static_cast<std::size_t>(from)];
        if (fi.f.dot(ff.f) < 0.0) fi.f = -fi.f;
        if (fi.s.dot(ff.s) < 0.0) fi.s = -fi.s;
        fi.n = fi.f.cross(fi.s);
        level.emplace_back(i, fi);
      }
      int any = !level.empty();
      MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_LOR, comm);
      if (!any) break;
      for (const auto& [i, fi] : level) {
        frames[i] = fi;
        seen[i] = 1;
      }
      frames_to_copies(exchange, frames);
      flags_to_copies(exchange, seen);
    }
  }
}

}  // namespace

FiberField fibers_from_dti(const Mesh& mesh, const DtiOptions& opt, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::string path = opt.image.string();
  const bool tensor = opt.kind == DtiOptions::Tensor;
  const Volume img = read_volume(opt.image, tensor ? "DTI tensor image" : "DTI vector image");
  const int expected = tensor ? 6 : 3;
  if (img.components != expected)
    throw InputError(at_location(
        path, 0,
        "has " + std::to_string(img.components) + " components per voxel; expected " + std::to_string(expected) +
            (tensor ? " for a tensor image (FSL dtifit _tensor: Dxx Dxy Dxz Dyy Dyz Dzz, a 4D image with 6 volumes)"
                    : " for a vector image (the principal eigenvector, FSL dtifit _V1)")));

  Volume fa_img;
  const bool have_fa = !opt.fa.empty();
  if (have_fa) {
    fa_img = read_volume(opt.fa, "FA image");
    if (fa_img.components != 1)
      throw InputError(at_location(
          fa_img.path, 0, "FA image has " + std::to_string(fa_img.components) + " components per voxel; expected 1"));
    if (fa_img.dims != img.dims)
      throw InputError(at_location(fa_img.path, 0,
                                   "FA image is " + fa_img.size_str() + " voxels but the DTI image " + path + " is " +
                                       img.size_str() + "; they must be on the same voxel grid"));
    const double tol = 1e-2 * img.index_to_world.topLeftCorner<3, 3>().colwise().norm().minCoeff();
    if (!((fa_img.index_to_world - img.index_to_world).cwiseAbs().maxCoeff() <= tol))
      throw InputError(at_location(fa_img.path, 0,
                                   "FA image has another voxel-to-world geometry (sform/qform) than "
                                   "the DTI image " +
                                       path + "; they must be on the same voxel grid"));
  } else if (!tensor && opt.fa_min > 0.0) {
    throw InputError(at_location(path, 0,
                                 "fa_min = " + std::to_string(opt.fa_min) +
                                     " needs an FA image for a vector image (FA can only be computed "
                                     "from tensors)"));
  }

  const Eigen::Matrix4d& T = opt.transform;
  if (!T.allFinite() || T.row(3) != Eigen::RowVector4d(0, 0, 0, 1) ||
      std::abs(T.topLeftCorner<3, 3>().determinant()) < 1e-12)
    throw InputError(at_location(path, 0,
                                 "the image-to-mesh transform must be an invertible affine 4x4 matrix "
                                 "(last row 0 0 0 1)"));
  const Eigen::Matrix4d mesh_to_index = img.index_to_world.inverse() * T.inverse();
  // Directions: components -> image world -> mesh.
  Mat3 to_world = Mat3::Identity();
  if (opt.components == DtiOptions::VoxelAxes) {
    to_world = img.file_axes;
    if (to_world.determinant() > 0.0) to_world.col(0) *= -1.0;  // FSL's radiological x flip
  }
  const Mat3 to_mesh = T.topLeftCorner<3, 3>() * to_world;

  Sampler sampler(img, have_fa ? &fa_img : nullptr, opt);
  const std::size_t nn = mesh.X.size();
  FiberField field;
  field.location = FiberField::Location::Node;
  field.frames.resize(nn);
  std::vector<char> valid(nn, 0);
  unsigned long long outside = 0, masked = 0;
  for (std::size_t i = 0; i < nn; ++i) {
    const Vec3 c = (mesh_to_index * mesh.X[i].homogeneous()).head<3>();
    const unsigned long long owned = mesh.node_owner[i] == rank;  // counted where owned
    Vec3 f, s;
    switch (sampler.sample(c, f, s)) {
      case Sampler::Result::Outside: outside += owned; continue;
      case Sampler::Result::Masked: masked += owned; continue;
      case Sampler::Result::Valid: break;
    }
    const Vec3 fm = to_mesh * f;
    if (!(fm.norm() > 0.0)) {
      masked += owned;
      continue;
    }
    field.frames[i] = orthonormal_frame(fm, to_mesh * s);
    valid[i] = 1;
  }

  MPI_Allreduce(MPI_IN_PLACE, &outside, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &masked, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  const auto global_nodes = static_cast<unsigned long long>(mesh.global_nodes);
  if (outside + masked == global_nodes) {
    Eigen::AlignedBox3d mesh_box, image_box, image_in_mesh;
    for (const auto& x : mesh.X) mesh_box.extend(x);
    MPI_Allreduce(MPI_IN_PLACE, mesh_box.min().data(), 3, MPI_DOUBLE, MPI_MIN, comm);
    MPI_Allreduce(MPI_IN_PLACE, mesh_box.max().data(), 3, MPI_DOUBLE, MPI_MAX, comm);
    for (int corner = 0; corner < 8; ++corner) {
      Eigen::Vector4d idx(0, 0, 0, 1);
      for (int d = 0; d < 3; ++d) idx[d] = ((corner >> d) & 1) ? img.dims[d] - 0.5 : -0.5;
      const Eigen::Vector4d w = img.index_to_world * idx;
      image_box.extend(w.head<3>());
      image_in_mesh.extend((T * w).head<3>());
    }
    std::string msg = "the image does not cover the mesh: no mesh node has valid data (" + std::to_string(outside) +
                      " of " + std::to_string(global_nodes) + " nodes lie outside the image, " + std::to_string(masked) +
                      " in voxels that are masked (FA < " + std::to_string(opt.fa_min) +
                      ") or zero, NaN or not positive definite); mesh bounding box " + box_str(mesh_box) +
                      ", image world bounding box " + box_str(image_box);
    if (!T.isIdentity()) msg += " (" + box_str(image_in_mesh) + " in mesh coordinates through the transform)";
    msg += "; check the image-to-mesh transform and the units (mm)";
    throw InputError(at_location(path, 0, msg));
  }

  const NodeGraph graph = node_graph(mesh);
  const NodeExchange exchange(mesh, comm);
  field.filled = static_cast<int>(outside + masked);
  const auto unreached = fill_from_neighbours(graph, mesh, exchange, comm, field.frames, valid);
  unsigned long long lost = unreached.size();
  MPI_Allreduce(MPI_IN_PLACE, &lost, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  collectively(comm, [&] {  // the example node from the lowest rank that has one
    if (unreached.empty()) return;
    const Vec3& x = mesh.X[unreached.front()];
    std::ostringstream os;
    os.precision(6);
    os << lost << " mesh nodes are in a part of the mesh that has no node with valid image data (e.g. node "
       << mesh.global_node[unreached.front()] << " at (" << x.x() << ", " << x.y() << ", " << x.z()
       << ")); the image does not cover that part of the mesh";
    throw InputError(at_location(path, 0, os.str()));
  });
  make_signs_consistent(graph, mesh, exchange, comm, field.frames);

  field.source = path + " (DTI " + (tensor ? "tensor" : "vector") + " image, " +
                 (opt.interpolation == DtiOptions::Nearest ? "nearest voxel"
                  : tensor                                 ? "log-Euclidean interpolation"
                                                           : "trilinear interpolation") +
                 (have_fa ? ", FA from " + fa_img.path : std::string()) +
                 (opt.fa_min > 0.0 ? ", FA >= " + std::to_string(opt.fa_min) : std::string()) + ")";
  return field;
}

}  // namespace poroheart
