// Fiber-field importers: DTI (NIfTI tensor / vector images), VTU arrays, openCARP .lon.
// Meshes are built in memory (Tet4 cubes); images are written with vtkNIFTIImageWriter, byte by
// byte from the NIfTI-1 header definition (independent of VTK), or by tools/make_synthetic_dti.py.
#include "core/errors.hpp"
#include "fibers/dti_import.hpp"
#include "fibers/vector_import.hpp"

#include <gtest/gtest.h>

#include "input_error.hpp"
#include "temp_dir_test.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using poroheart::DtiOptions;
using poroheart::FiberField;
using poroheart::FiberFrame;
using poroheart::InputError;
using poroheart::Mat3;
using poroheart::Mesh;
using poroheart::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

class FiberImport : public poroheart::testing::TempDirTest {};

// ----- meshes -----------------------------------------------------------------------------------

// The box [lo, hi] cut into n^3 hexahedra, each split into 6 Tet4 (Kuhn), positively oriented.
Mesh box_mesh(const Vec3& lo, const Vec3& hi, int n) {
  Mesh m;
  m.source = "box";
  m.cells.type = poroheart::CellType::Tet4;
  auto id = [n](int i, int j, int k) { return static_cast<std::int64_t>(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.X.push_back(lo + (hi - lo).cwiseProduct(Vec3(i, j, k) / n));
  std::array<int, 3> perm = {0, 1, 2};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        std::sort(perm.begin(), perm.end());
        do {
          std::array<int, 3> c = {i, j, k};
          std::array<std::int64_t, 4> t{};
          t[0] = id(c[0], c[1], c[2]);
          for (int a = 0; a < 3; ++a) {
            ++c[perm[a]];
            t[a + 1] = id(c[0], c[1], c[2]);
          }
          const Vec3 &x0 = m.X[t[0]], &x1 = m.X[t[1]], &x2 = m.X[t[2]], &x3 = m.X[t[3]];
          if ((x1 - x0).cross(x2 - x0).dot(x3 - x0) < 0) std::swap(t[2], t[3]);
          m.cells.nodes.insert(m.cells.nodes.end(), t.begin(), t.end());
          m.cells.tags.push_back(1);
        } while (std::next_permutation(perm.begin(), perm.end()));
      }
  m.facets.type = poroheart::CellType::Tri3;
  keep_whole(m);
  return m;
}

void apply(const Eigen::Matrix4d& T, Mesh& m) {
  for (auto& x : m.X) x = (T * x.homogeneous()).head<3>();
}

Eigen::Matrix4d affine(const Mat3& A, const Vec3& t) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = A;
  M.topRightCorner<3, 1>() = t;
  return M;
}

Mat3 rotation(double ax, double ay, double az) {  // degrees, R = Rz Ry Rx
  using Eigen::AngleAxisd;
  return (AngleAxisd(az * kPi / 180, Vec3::UnitZ()) * AngleAxisd(ay * kPi / 180, Vec3::UnitY()) *
          AngleAxisd(ax * kPi / 180, Vec3::UnitX()))
      .toRotationMatrix();
}

// ----- checks -----------------------------------------------------------------------------------

void expect_orthonormal(const FiberField& field) {
  for (std::size_t i = 0; i < field.frames.size(); ++i) {
    const FiberFrame& fr = field.frames[i];
    ASSERT_NEAR(fr.f.norm(), 1.0, 1e-10) << "frame " << i;
    ASSERT_NEAR(fr.s.norm(), 1.0, 1e-10) << "frame " << i;
    ASSERT_NEAR(fr.f.dot(fr.s), 0.0, 1e-10) << "frame " << i;
    ASSERT_LT((fr.n - fr.f.cross(fr.s)).norm(), 1e-10) << "frame " << i;
  }
}

// |a . b| = 1 for axial directions (a and -a are the same fiber).
double axial_error(const Vec3& a, const Vec3& b) { return 1.0 - std::abs(a.normalized().dot(b.normalized())); }
double axial_angle_deg(const Vec3& a, const Vec3& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180.0 / kPi;
}

// Expects f() to throw an InputError whose message names `file` and contains each needle.
template <class F>
void expect_input_error(F&& f, const fs::path& file, std::initializer_list<std::string> needles) {
  const std::string msg = input_error(f);
  EXPECT_NE(msg.find(file.string()), std::string::npos) << "message does not name the file: " << msg;
  for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << "missing '" << n << "' in: " << msg;
}

// ----- images -----------------------------------------------------------------------------------

using VoxelFn = std::function<std::vector<double>(int, int, int)>;  // VTK / file index -> values

Mat3 tensor_from(const Vec3& f, const Vec3& s, const Vec3& lam = Vec3(1.7e-3, 0.5e-3, 0.3e-3)) {
  const Vec3 n = f.cross(s);
  return lam[0] * f * f.transpose() + lam[1] * s * s.transpose() + lam[2] * n * n.transpose();
}
std::vector<double> fsl6(const Mat3& D) {  // FSL dtifit order
  return {D(0, 0), D(0, 1), D(0, 2), D(1, 1), D(1, 2), D(2, 2)};
}

vtkNew<vtkMatrix4x4> vtk_matrix(const Eigen::Matrix4d& M) {
  vtkNew<vtkMatrix4x4> m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, M(r, c));
  return m;
}

struct VtkImageSpec {
  std::array<int, 3> dims{6, 6, 6};
  Vec3 spacing{1, 1, 1};
  int components = 6;
  const Eigen::Matrix4d* sform = nullptr;  // VTK data coordinates -> world (writer's convention)
  const Eigen::Matrix4d* qform = nullptr;
  double qfac = 1.0;
};

// Writes with vtkNIFTIImageWriter; multi-component images as a 4D series of volumes (FSL layout).
void write_vtk_nifti(const fs::path& file, const VtkImageSpec& spec, const VoxelFn& value) {
  vtkNew<vtkImageData> img;
  img->SetDimensions(spec.dims[0], spec.dims[1], spec.dims[2]);
  img->SetSpacing(spec.spacing.data());
  img->SetOrigin(0, 0, 0);
  img->AllocateScalars(VTK_FLOAT, spec.components);
  vtkDataArray* a = img->GetPointData()->GetScalars();
  for (int k = 0; k < spec.dims[2]; ++k)
    for (int j = 0; j < spec.dims[1]; ++j)
      for (int i = 0; i < spec.dims[0]; ++i) {
        const auto v = value(i, j, k);
        const vtkIdType id = i + spec.dims[0] * (j + static_cast<vtkIdType>(spec.dims[1]) * k);
        for (int c = 0; c < spec.components; ++c) a->SetComponent(id, c, v[static_cast<std::size_t>(c)]);
      }
  vtkNew<vtkNIFTIImageWriter> w;
  w->SetInputData(img);
  w->SetFileName(file.string().c_str());
  if (spec.components > 1) w->SetTimeDimension(spec.components);
  if (spec.sform) w->SetSFormMatrix(vtk_matrix(*spec.sform));
  if (spec.qform) w->SetQFormMatrix(vtk_matrix(*spec.qform));
  w->SetQFac(spec.qfac);
  w->Write();
  ASSERT_EQ(w->GetErrorCode(), 0u) << file;
}

// A NIfTI-1 file written byte by byte (layout of nifti1.h), float32, little-endian: the test of
// our voxel -> world mapping that does not depend on VTK's writer.
struct RawNifti {
  std::array<int, 3> dims{5, 6, 7};
  int volumes = 3;
  std::array<float, 4> pixdim{1, 1, 1, 1};  // pixdim[0] = qfac
  short qform_code = 0, sform_code = 0;
  std::array<float, 6> quatern{};  // b, c, d, qoffset_x, y, z
  std::array<std::array<float, 4>, 3> srow{};
};
void write_raw_nifti(const fs::path& file, const RawNifti& h, const VoxelFn& value) {  // value(file i, j, k)
  std::array<char, 352> hdr{};
  auto put = [&](int off, const auto& v) { std::memcpy(hdr.data() + off, &v, sizeof(v)); };
  put(0, std::int32_t{348});
  const std::array<short, 8> dim = {
      short(h.volumes > 1 ? 4 : 3), short(h.dims[0]), short(h.dims[1]), short(h.dims[2]), short(h.volumes), 1, 1, 1};
  put(40, dim);
  put(70, short{16});  // NIFTI_TYPE_FLOAT32
  put(72, short{32});
  const std::array<float, 8> pixdim = {h.pixdim[0], h.pixdim[1], h.pixdim[2], h.pixdim[3], 1, 1, 1, 1};
  put(76, pixdim);
  put(108, 352.0f);  // vox_offset
  put(112, 1.0f);    // scl_slope
  put(252, h.qform_code);
  put(254, h.sform_code);
  put(256, h.quatern);
  for (int r = 0; r < 3; ++r) put(280 + 16 * r, h.srow[static_cast<std::size_t>(r)]);
  std::memcpy(hdr.data() + 344, "n+1", 4);
  std::ofstream out(file, std::ios::binary);
  out.write(hdr.data(), hdr.size());
  const std::size_t nvox = static_cast<std::size_t>(h.dims[0]) * h.dims[1] * h.dims[2];
  std::vector<float> data(nvox * static_cast<std::size_t>(h.volumes));
  for (int k = 0; k < h.dims[2]; ++k)
    for (int j = 0; j < h.dims[1]; ++j)
      for (int i = 0; i < h.dims[0]; ++i) {
        const auto v = value(i, j, k);
        const std::size_t id = static_cast<std::size_t>(i + h.dims[0] * (j + h.dims[1] * k));
        for (int c = 0; c < h.volumes; ++c) data[id + nvox * static_cast<std::size_t>(c)] = static_cast<float>(v[c]);
      }
  out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size() * sizeof(float)));
}

// ----- VTU / .lon files -------------------------------------------------------------------------

struct VtuArray {
  std::string name;
  int components;
  std::vector<double> values;
};
// The mesh as a .vtu (optionally with extra Tri3 facet cells after the tets) with arrays.
void write_vtu(const fs::path& file, const Mesh& m, const std::vector<VtuArray>& point_arrays,
               const std::vector<VtuArray>& cell_arrays, int extra_facets = 0) {
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  for (const auto& x : m.X) pts->InsertNextPoint(x.data());
  g->SetPoints(pts);
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    vtkIdType ids[4];
    for (int a = 0; a < 4; ++a) ids[a] = m.cells.cell(c)[static_cast<std::size_t>(a)];
    g->InsertNextCell(10, 4, ids);  // VTK_TETRA
  }
  for (int f = 0; f < extra_facets; ++f) {
    vtkIdType ids[3];
    for (int a = 0; a < 3; ++a) ids[a] = m.cells.cell(static_cast<std::size_t>(f))[static_cast<std::size_t>(a)];
    g->InsertNextCell(5, 3, ids);  // VTK_TRIANGLE
  }
  auto add = [](vtkFieldData* data, const VtuArray& a) {
    vtkNew<vtkDoubleArray> arr;
    arr->SetName(a.name.c_str());
    arr->SetNumberOfComponents(a.components);
    arr->SetNumberOfTuples(static_cast<vtkIdType>(a.values.size() / static_cast<std::size_t>(a.components)));
    for (std::size_t k = 0; k < a.values.size(); ++k) arr->SetValue(static_cast<vtkIdType>(k), a.values[k]);
    data->AddArray(arr);
  };
  for (const auto& a : point_arrays) add(g->GetPointData(), a);
  for (const auto& a : cell_arrays) add(g->GetCellData(), a);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(g);
  w->SetFileName(file.string().c_str());
  ASSERT_EQ(w->Write(), 1);
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  for (const auto& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

// A smooth per-node direction field (not parallel to its sheet).
Vec3 fiber_at(const Vec3& x) { return Vec3(1.0, 0.3 * x.y(), 0.2 + 0.1 * x.z()); }
Vec3 sheet_at(const Vec3& x) { return Vec3(-0.2 * x.x(), 1.0, 0.1); }

// Nodes of `m` whose continuous index c = (x - t) / spacing (axis-aligned image) lies outside
// [-0.5, n - 0.5].
int count_outside(const Mesh& m, const Vec3& t, const Vec3& sp, const std::array<int, 3>& dims) {
  int out = 0;
  for (const auto& x : m.X) {
    const Vec3 c = (x - t).cwiseQuotient(sp);
    bool inside = true;
    for (int d = 0; d < 3; ++d) inside = inside && c[d] >= -0.5 && c[d] <= dims[d] - 0.5;
    out += inside ? 0 : 1;
  }
  return out;
}

}  // namespace

// ================================================================================================
// DTI: geometry and sampling
// ================================================================================================

// A uniform tensor gives its eigenvectors at every node, with both interpolations, also through
// a rigid image-to-mesh transform (directions rotate with it).
TEST_F(FiberImport, UniformTensorGivesEigenvectors) {
  const Vec3 f0 = Vec3(1, 2, 0.5).normalized();
  const Vec3 s0 = f0.unitOrthogonal().normalized();
  const Eigen::Matrix4d sform = affine(rotation(15, -20, 35), Vec3(-3, 4, 10));
  VtkImageSpec spec;
  spec.dims = {7, 8, 6};
  spec.spacing = {1.5, 1.2, 2.0};
  spec.sform = &sform;
  const fs::path file = dir_ / "uniform_tensor.nii";
  write_vtk_nifti(file, spec, [&](int, int, int) { return fsl6(tensor_from(f0, s0)); });

  const Eigen::Matrix4d T = affine(rotation(-40, 10, 70), Vec3(100, -50, 7));  // image world -> mesh
  // A mesh inside the image (its index box is [0, 6] x [0, 7] x [0, 5] at the voxel centres).
  Mesh mesh = box_mesh(Vec3(1.5, 1.2, 2.0), Vec3(7.5, 7.2, 8.0), 3);
  apply(sform, mesh);  // now in image world coordinates
  apply(T, mesh);      // now in mesh coordinates
  for (auto interp : {DtiOptions::LogEuclidean, DtiOptions::Nearest}) {
    DtiOptions opt;
    opt.image = file;
    opt.interpolation = interp;
    opt.transform = T;
    const FiberField field = poroheart::fibers_from_dti(mesh, opt);
    ASSERT_EQ(field.frames.size(), mesh.X.size());
    EXPECT_EQ(field.location, FiberField::Location::Node);
    EXPECT_EQ(field.filled, 0);
    expect_orthonormal(field);
    const Mat3 R = T.topLeftCorner<3, 3>();
    for (const auto& fr : field.frames) {
      EXPECT_LT(axial_error(fr.f, R * f0), 1e-6);
      EXPECT_LT(axial_error(fr.s, R * s0), 1e-6);
    }
  }
}

// Trilinear interpolation reproduces a linear field exactly, so a vector image whose value is
// (world position - c0) must give f = normalize(X - c0) at every node: any error in the voxel
// -> world mapping (rotation, translation, spacing, slice order) shows up. Images written by
// vtkNIFTIImageWriter with an sform, a qform, and a qform with qfac = -1.
TEST_F(FiberImport, SformAndQformGeometryIsHonoured) {
  const Vec3 c0(-300, 40, -20);  // far away: all vectors point about the same way
  const Vec3 sp(0.7, 1.1, 0.9);
  const std::array<int, 3> dims = {9, 7, 8};
  const Eigen::Matrix4d M = affine(rotation(25, -15, 50), Vec3(12.5, -7.25, 33));
  auto world = [&](int i, int j, int k) -> Vec3 {
    return (M * Vec3(i * sp[0], j * sp[1], k * sp[2]).homogeneous()).head<3>();
  };
  Mesh mesh = box_mesh(Vec3(1.3 * sp[0], 1.2 * sp[1], 1.1 * sp[2]), Vec3(7.4 * sp[0], 5.3 * sp[1], 6.2 * sp[2]), 3);
  apply(M, mesh);

  struct Case {
    const char* name;
    const Eigen::Matrix4d* sform;
    const Eigen::Matrix4d* qform;
    double qfac;
  };
  for (const Case& cs :
       {Case{"sform", &M, nullptr, 1.0}, Case{"qform", nullptr, &M, 1.0}, Case{"qform_qfac-1", nullptr, &M, -1.0}}) {
    SCOPED_TRACE(cs.name);
    VtkImageSpec spec;
    spec.dims = dims;
    spec.spacing = sp;
    spec.components = 3;
    spec.sform = cs.sform;
    spec.qform = cs.qform;
    spec.qfac = cs.qfac;
    const fs::path file = dir_ / (std::string(cs.name) + ".nii.gz");
    write_vtk_nifti(file, spec, [&](int i, int j, int k) {
      const Vec3 v = world(i, j, k) - c0;
      return std::vector<double>{v.x(), v.y(), v.z()};
    });
    DtiOptions opt;
    opt.image = file;
    opt.kind = DtiOptions::Vector;
    const FiberField field = poroheart::fibers_from_dti(mesh, opt);
    EXPECT_EQ(field.filled, 0);
    expect_orthonormal(field);
    double worst = 0.0;
    for (std::size_t i = 0; i < mesh.X.size(); ++i)
      worst = std::max(worst, (field.frames[i].f - (mesh.X[i] - c0).normalized()).norm());
    EXPECT_LT(worst, 2e-6);  // a 0.01 mm position error would give ~3e-5
  }
}

// The same check with NIfTI-1 headers written byte by byte from the standard (nifti1.h):
//   sform only, with a negative determinant (VTK reverses the slices);
//   qform only, with qfac = -1 (pixdim[0] = -1; VTK reverses the slices);
//   both, where the sform must win over a deliberately different qform.
// The voxel values are computed from the NIfTI formulas for file indices (i, j, k).
TEST_F(FiberImport, HandWrittenNiftiSformAndQfac) {
  const Vec3 c0(50, -400, 30);
  RawNifti base;
  base.dims = {6, 7, 5};
  base.pixdim = {1.0f, 0.8f, 1.25f, 1.5f};
  // sform with a flip of k and a rotation: world = A (i, j, k) + t.
  const Mat3 R = rotation(10, 30, -20);
  Mat3 A = R * Vec3(0.8, 1.25, -1.5).asDiagonal();
  const Vec3 t(-20.5, 13.0, 7.75);
  // qform: R from the quaternion (b, c, d), x = R diag(pixdim) (i, j, qfac k) + qoffset.
  const Eigen::Quaterniond q(R);
  const Eigen::Quaterniond qp = q.w() < 0 ? Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;

  struct Case {
    const char* name;
    short qcode, scode;
    float qfac;
    bool sform_wins;
  };
  for (const Case& cs : {Case{"sform_negative_det", 0, 2, 1.0f, true}, Case{"qform_qfac-1", 1, 0, -1.0f, false},
                         Case{"both_sform_wins", 1, 1, 1.0f, true}}) {
    SCOPED_TRACE(cs.name);
    RawNifti h = base;
    h.qform_code = cs.qcode;
    h.sform_code = cs.scode;
    h.pixdim[0] = cs.qfac;
    const Vec3 qoff = cs.sform_wins ? Vec3(99, 99, 99) : t;  // a wrong qform when the sform must win
    h.quatern = {float(qp.x()), float(qp.y()), float(qp.z()), float(qoff.x()), float(qoff.y()), float(qoff.z())};
    for (int r = 0; r < 3; ++r) h.srow[r] = {float(A(r, 0)), float(A(r, 1)), float(A(r, 2)), float(t[r])};
    // The world position of file voxel (i, j, k) by the method the header selects.
    const Mat3 Rq = qp.toRotationMatrix();
    auto world = [&](int i, int j, int k) -> Vec3 {
      if (cs.sform_wins)
        return Vec3(h.srow[0][0] * i + h.srow[0][1] * j + h.srow[0][2] * k + h.srow[0][3],
                    h.srow[1][0] * i + h.srow[1][1] * j + h.srow[1][2] * k + h.srow[1][3],
                    h.srow[2][0] * i + h.srow[2][1] * j + h.srow[2][2] * k + h.srow[2][3]);
      return Rq * Vec3(h.pixdim[1] * i, h.pixdim[2] * j, h.pixdim[0] * h.pixdim[3] * k) +
             Vec3(h.quatern[3], h.quatern[4], h.quatern[5]);
    };
    const fs::path file = dir_ / (std::string(cs.name) + ".nii");
    write_raw_nifti(file, h, [&](int i, int j, int k) {
      const Vec3 v = world(i, j, k) - c0;
      return std::vector<double>{v.x(), v.y(), v.z()};
    });
    // Mesh nodes at known fractional file indices, mapped to world by the same formula (it is
    // affine, so it extends to fractional indices).
    const Vec3 w0 = world(0, 0, 0);
    const Mat3 J = (Mat3() << world(1, 0, 0) - w0, world(0, 1, 0) - w0, world(0, 0, 1) - w0).finished();
    Mesh mesh = box_mesh(Vec3(0.6, 1.3, 0.7), Vec3(4.2, 5.1, 3.3), 3);
    for (auto& x : mesh.X) x = J * x + w0;
    DtiOptions opt;
    opt.image = file;
    opt.kind = DtiOptions::Vector;
    const FiberField field = poroheart::fibers_from_dti(mesh, opt);
    EXPECT_EQ(field.filled, 0);
    expect_orthonormal(field);
    double worst = 0.0;
    for (std::size_t i = 0; i < mesh.X.size(); ++i)
      worst = std::max(worst, (field.frames[i].f - (mesh.X[i] - c0).normalized()).norm());
    EXPECT_LT(worst, 2e-6);
  }
}

// A fiber angle that varies with world x, theta(x) = k x, in a rotated, translated image:
// log-Euclidean interpolation follows theta between voxel centres; nearest is off by up to half
// a voxel's worth of rotation; the two differ where nodes are between voxel centres.
TEST_F(FiberImport, FiberAngleFollowsWorldPosition) {
  const Mat3 R = rotation(0, 0, 30);  // grid rotated about z: world x mixes i and j
  const Vec3 sp(1.0, 1.0, 1.0);
  const Eigen::Matrix4d M = affine(R, Vec3(-4, 2, 5));
  const double k = 8.0 * kPi / 180.0;  // 8 degrees per mm of world x
  auto fiber_world = [&](const Vec3& x) { return Vec3(std::cos(k * x.x()), std::sin(k * x.x()), 0.0); };
  VtkImageSpec spec;
  spec.dims = {10, 10, 4};
  spec.spacing = sp;
  spec.sform = &M;
  const fs::path file = dir_ / "angle.nii";
  write_vtk_nifti(file, spec, [&](int i, int j, int kk) {
    const Vec3 x = (M * Vec3(i, j, kk).homogeneous()).head<3>();
    return fsl6(tensor_from(fiber_world(x), Vec3::UnitZ()));
  });
  Mesh mesh = box_mesh(Vec3(2.3, 2.2, 1.1), Vec3(7.6, 7.4, 2.3), 6);
  apply(M, mesh);
  double err_log = 0.0, err_near = 0.0, diff = 0.0;
  FiberField fields[2];
  for (int m = 0; m < 2; ++m) {
    DtiOptions opt;
    opt.image = file;
    opt.interpolation = m == 0 ? DtiOptions::LogEuclidean : DtiOptions::Nearest;
    fields[m] = poroheart::fibers_from_dti(mesh, opt);
    expect_orthonormal(fields[m]);
    for (std::size_t i = 0; i < mesh.X.size(); ++i) {
      const double e = axial_angle_deg(fields[m].frames[i].f, fiber_world(mesh.X[i]));
      (m == 0 ? err_log : err_near) = std::max(m == 0 ? err_log : err_near, e);
      EXPECT_LT(axial_error(fields[m].frames[i].s, Vec3::UnitZ()), 1e-6);
    }
  }
  for (std::size_t i = 0; i < mesh.X.size(); ++i)
    diff = std::max(diff, axial_angle_deg(fields[0].frames[i].f, fields[1].frames[i].f));
  // Half a voxel diagonal in the grid plane is 0.71 mm -> up to 5.7 degrees for nearest.
  EXPECT_LT(err_log, 0.5);
  EXPECT_LT(err_near, 8.0 * std::sqrt(0.5) + 0.1);
  EXPECT_GT(err_near, 2.0);
  EXPECT_GT(diff, 2.0);
}

// A uniform vector image (FSL V1 style) with the sign flipped in every other voxel: nearest and
// trilinear both give the fiber, and signs come out consistent along every mesh edge.
TEST_F(FiberImport, SignsAreConsistentAlongMeshEdges) {
  const Vec3 f0 = Vec3(0.3, -1, 0.6).normalized();
  const Eigen::Matrix4d M = affine(Mat3::Identity(), Vec3(0, 0, 0));
  VtkImageSpec spec;
  spec.dims = {6, 6, 6};
  spec.components = 3;
  spec.sform = &M;
  const fs::path file = dir_ / "v1.nii";
  write_vtk_nifti(file, spec, [&](int i, int j, int k) {
    const Vec3 v = ((i + j + k) % 2 ? -2.5 : 1.0) * f0;
    return std::vector<double>{v.x(), v.y(), v.z()};
  });
  const Mesh mesh = box_mesh(Vec3(0.2, 0.1, 0.3), Vec3(4.9, 4.8, 4.7), 5);
  for (auto interp : {DtiOptions::LogEuclidean, DtiOptions::Nearest}) {
    DtiOptions opt;
    opt.image = file;
    opt.kind = DtiOptions::Vector;
    opt.interpolation = interp;
    const FiberField field = poroheart::fibers_from_dti(mesh, opt);
    expect_orthonormal(field);
    int bad = 0;
    for (std::size_t c = 0; c < mesh.cells.size(); ++c)
      for (auto a : mesh.cells.cell(c))
        for (auto b : mesh.cells.cell(c)) {
          const FiberFrame &fa = field.frames[a], &fb = field.frames[b];
          bad += fa.f.dot(fb.f) <= 0.0 || fa.s.dot(fb.s) <= 0.0;
        }
    EXPECT_EQ(bad, 0);
    for (const auto& fr : field.frames) EXPECT_LT(axial_error(fr.f, f0), 1e-6);
  }
}

// Nodes beyond the image are filled from their neighbours and counted.
TEST_F(FiberImport, NodesOutsideTheImageAreFilledAndCounted) {
  const Vec3 f0 = Vec3(1, 1, 0).normalized(), s0 = Vec3(0, 0, 1);
  const Vec3 t(10, 20, 30), sp(1.0, 2.0, 1.5);
  const Eigen::Matrix4d M = affine(Mat3::Identity(), t);
  VtkImageSpec spec;
  spec.dims = {5, 5, 5};
  spec.spacing = sp;
  spec.sform = &M;
  const fs::path file = dir_ / "small.nii";
  write_vtk_nifti(file, spec, [&](int, int, int) { return fsl6(tensor_from(f0, s0)); });
  // The image spans x in [9.5, 14.5]; the mesh goes on to x = 19.
  const Mesh mesh = box_mesh(Vec3(10.1, 21, 31), Vec3(19.1, 27, 35), 6);
  const int expected = count_outside(mesh, t, sp, spec.dims);
  ASSERT_GT(expected, 10);
  ASSERT_LT(expected, static_cast<int>(mesh.X.size()));
  DtiOptions opt;
  opt.image = file;
  const FiberField field = poroheart::fibers_from_dti(mesh, opt);
  EXPECT_EQ(field.filled, expected);
  expect_orthonormal(field);
  for (const auto& fr : field.frames) {  // filled from a uniform field: the same frame
    EXPECT_LT(axial_error(fr.f, f0), 1e-8);
    EXPECT_LT(axial_error(fr.s, s0), 1e-8);
  }
}

// Filled nodes take values between those of their valid neighbours (not a constant default).
TEST_F(FiberImport, FilledNodesInterpolateTheirNeighbours) {
  // Fiber along +x left of world x = 3 and along +y right of it: a hole in the middle (masked by
  // FA) must be filled with directions from both sides.
  VtkImageSpec spec;
  spec.dims = {8, 3, 3};
  const fs::path file = dir_ / "two_sides.nii", fa = dir_ / "two_sides_fa.nii";
  write_vtk_nifti(file, spec, [&](int i, int, int) {
    return fsl6(tensor_from(i < 4 ? Vec3::UnitX() : Vec3::UnitY(), Vec3::UnitZ()));
  });
  VtkImageSpec faspec = spec;
  faspec.components = 1;
  write_vtk_nifti(fa, faspec, [&](int i, int, int) { return std::vector<double>{i >= 3 && i <= 4 ? 0.05 : 0.7}; });
  const Mesh mesh = box_mesh(Vec3(0, 0, 0), Vec3(7, 2, 2), 7);  // nodes at the voxel centres
  DtiOptions opt;
  opt.image = file;
  opt.fa = fa;
  opt.fa_min = 0.2;
  opt.interpolation = DtiOptions::Nearest;
  const FiberField field = poroheart::fibers_from_dti(mesh, opt);
  EXPECT_EQ(field.filled, 2 * 8 * 8);  // the node planes x = 3 and x = 4
  expect_orthonormal(field);
  for (std::size_t i = 0; i < mesh.X.size(); ++i) {
    const double x = mesh.X[i].x();
    const Vec3& f = field.frames[i].f;
    if (x < 2.5) {
      EXPECT_LT(axial_error(f, Vec3::UnitX()), 1e-8);
    }
    if (x > 4.5) {
      EXPECT_LT(axial_error(f, Vec3::UnitY()), 1e-8);
    }
    if (x > 2.5 && x < 4.5) {  // in the hole: strictly between the two sides' directions
      EXPECT_GT(std::abs(f.x()), 0.05) << "node " << i;
      EXPECT_GT(std::abs(f.y()), 0.05) << "node " << i;
      EXPECT_NEAR(f.z(), 0.0, 1e-8);
    }
  }
}

// FA masking: from an FA image (nearest: a node is masked iff its voxel is) and, without an FA
// image, from the tensor itself (isotropic voxels have FA 0).
TEST_F(FiberImport, FaMaskingCountsFilledNodes) {
  const Vec3 f0 = Vec3::UnitY(), s0 = Vec3::UnitX();
  VtkImageSpec spec;
  spec.dims = {6, 6, 6};
  const fs::path file = dir_ / "t.nii", fa = dir_ / "fa.nii";
  auto low = [](int i, int j, int) { return i <= 1 && j <= 2; };  // the masked voxels
  write_vtk_nifti(file, spec, [&](int i, int j, int k) {
    return fsl6(low(i, j, k) ? Mat3(1e-3 * Mat3::Identity()) : tensor_from(f0, s0));
  });
  VtkImageSpec faspec = spec;
  faspec.components = 1;
  write_vtk_nifti(fa, faspec, [&](int i, int j, int k) { return std::vector<double>{low(i, j, k) ? 0.1 : 0.8}; });
  const Mesh mesh = box_mesh(Vec3(0, 0, 0), Vec3(5, 5, 5), 5);  // nodes at voxel centres
  int expected = 0;
  for (const auto& x : mesh.X) expected += low(int(std::lround(x.x())), int(std::lround(x.y())), 0);
  ASSERT_EQ(expected, 2 * 3 * 6);
  for (bool with_fa_image : {true, false}) {
    SCOPED_TRACE(with_fa_image ? "FA image" : "FA from tensor");
    DtiOptions opt;
    opt.image = file;
    if (with_fa_image) opt.fa = fa;
    opt.fa_min = 0.3;
    opt.interpolation = DtiOptions::Nearest;
    const FiberField field = poroheart::fibers_from_dti(mesh, opt);
    EXPECT_EQ(field.filled, expected);
    expect_orthonormal(field);
    for (const auto& fr : field.frames) EXPECT_LT(axial_error(fr.f, f0), 1e-8);
    // Log-Euclidean: a node is masked only when all voxels around it are.
    opt.interpolation = DtiOptions::LogEuclidean;
    const FiberField le = poroheart::fibers_from_dti(mesh, opt);
    EXPECT_EQ(le.filled, expected);  // nodes are at voxel centres: only their own voxel counts
    // Without masking the isotropic voxels would be used: fa_min = 0 leaves them valid.
    opt.fa_min = 0.0;
    EXPECT_EQ(poroheart::fibers_from_dti(mesh, opt).filled, 0);
  }
  // Zero and NaN voxels are invalid whatever fa_min is.
  const fs::path holes = dir_ / "holes.nii";
  write_vtk_nifti(holes, spec, [&](int i, int j, int) {
    if (i == 0 && j == 0) return std::vector<double>(6, 0.0);
    if (i == 5 && j == 5) return std::vector<double>(6, std::numeric_limits<double>::quiet_NaN());
    if (i == 0 && j == 5) return fsl6(tensor_from(f0, s0, Vec3(1e-3, 0.5e-3, -0.2e-3)));  // not positive definite
    return fsl6(tensor_from(f0, s0));
  });
  DtiOptions opt;
  opt.image = holes;
  opt.interpolation = DtiOptions::Nearest;
  EXPECT_EQ(poroheart::fibers_from_dti(mesh, opt).filled, 3 * 6);
}

// An image that misses the mesh entirely is an InputError naming the image and both boxes.
TEST_F(FiberImport, ImageNotCoveringTheMeshIsAnInputError) {
  VtkImageSpec spec;
  const fs::path file = dir_ / "far.nii";
  write_vtk_nifti(file, spec, [&](int, int, int) { return fsl6(tensor_from(Vec3::UnitX(), Vec3::UnitY())); });
  const Mesh mesh = box_mesh(Vec3(100, 100, 100), Vec3(110, 110, 110), 2);
  DtiOptions opt;
  opt.image = file;
  expect_input_error(
      [&] { poroheart::fibers_from_dti(mesh, opt); }, file,
      {"does not cover the mesh", "mesh bounding box [100, 110]", "image world bounding box [-0.5, 5.5]"});
  // With a transform that would have put it in place, it works.
  opt.transform = affine(Mat3::Identity(), Vec3(100, 100, 100));
  const Mesh near = box_mesh(Vec3(101, 101, 101), Vec3(104, 104, 104), 2);
  EXPECT_EQ(poroheart::fibers_from_dti(near, opt).filled, 0);
  // All nodes masked is the same error.
  opt.transform = Eigen::Matrix4d::Identity();
  opt.fa_min = 0.99;
  expect_input_error([&] { poroheart::fibers_from_dti(box_mesh(Vec3(1, 1, 1), Vec3(4, 4, 4), 2), opt); }, file,
                     {"does not cover the mesh", "27 in voxels that are masked"});
}

TEST_F(FiberImport, DtiErrorsNameTheFile) {
  const Mesh mesh = box_mesh(Vec3(1, 1, 1), Vec3(4, 4, 4), 2);
  DtiOptions opt;
  opt.image = dir_ / "missing.nii";
  expect_input_error([&] { poroheart::fibers_from_dti(mesh, opt); }, opt.image, {"not found"});

  opt.image = dir_ / "text.nii";
  write_text(opt.image, "this is not an image\n");
  expect_input_error([&] { poroheart::fibers_from_dti(mesh, opt); }, opt.image, {"not a NIfTI file"});

  VtkImageSpec spec;
  spec.components = 3;
  opt.image = dir_ / "three.nii";
  write_vtk_nifti(opt.image, spec, [&](int, int, int) { return std::vector<double>{1, 0, 0}; });
  opt.kind = DtiOptions::Tensor;
  expect_input_error([&] { poroheart::fibers_from_dti(mesh, opt); }, opt.image, {"has 3 components", "expected 6"});
  spec.components = 6;
  opt.image = dir_ / "six.nii";
  write_vtk_nifti(opt.image, spec, [&](int, int, int) { return fsl6(tensor_from(Vec3::UnitX(), Vec3::UnitY())); });
  opt.kind = DtiOptions::Vector;
  expect_input_error([&] { poroheart::fibers_from_dti(mesh, opt); }, opt.image, {"has 6 components", "expected 3"});

  // FA image of another size, and of more than one component.
  opt.kind = DtiOptions::Tensor;
  VtkImageSpec faspec;
  faspec.dims = {6, 6, 5};
  faspec.components = 1;
  opt.fa = dir_ / "fa_small.nii";
  write_vtk_nifti(opt.fa, faspec, [&](int, int, int) { return std::vector<double>{0.5}; });
  expect_input_error([&] { poroheart::fibers_from_dti(mesh, opt); }, opt.fa,
                     {"6 x 6 x 5", "6 x 6 x 6", "same voxel grid"});
  faspec.dims = {6, 6, 6};
  faspec.components = 3;
  opt.fa = dir_ / "fa_three.nii";
  write_vtk_nifti(opt.fa, faspec, [&](int, int, int) { return std::vector<double>{0.5, 0.5, 0.5}; });
  expect_input_error([&] { poroheart::fibers_from_dti(mesh, opt); }, opt.fa, {"3 components", "expected 1"});
  opt.fa = dir_ / "fa_missing.nii";
  expect_input_error([&] { poroheart::fibers_from_dti(mesh, opt); }, opt.fa, {"FA image not found"});

  // fa_min on a vector image needs an FA image.
  opt.fa.clear();
  opt.kind = DtiOptions::Vector;
  opt.image = dir_ / "three.nii";
  opt.fa_min = 0.2;
  expect_input_error([&] { poroheart::fibers_from_dti(mesh, opt); }, opt.image, {"needs an FA image"});
}

// tools/make_synthetic_dti.py: a cylindrical shell with a helix from +60 (endo) to -60 (epi);
// a mesh block in the wall gets the helix angle of its transmural position, from the script's
// world-axes output (rotated grid, gzip) and from its FSL voxel-axes output (rotated grids, with
// reversed slices and without) read with components = VoxelAxes.
TEST_F(FiberImport, SyntheticHelixFromTheScript) {
  if (std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") != 0) GTEST_SKIP() << "numpy not available";
  const std::string script = std::string(PORO_SOURCE_DIR) + "/tools/make_synthetic_dti.py";
  const Vec3 center(5, -3, 2);
  const double r_endo = 6, r_epi = 10;
  auto run = [&](const std::string& prefix, const std::string& extra) {
    const std::string cmd = "/usr/bin/python3 " + script + " --out " + (dir_ / prefix).string() +
                            " --shape cylinder --radii 6 10 --length 6 --center 5 -3 2 --spacing 0.4 0.5 0.45 " +
                            extra + " >/dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  };
  run("world", "--rotation 10 -5 25 --gzip");
  run("fsl", "--rotation -20 15 40 --flip-k --components fsl");  // det < 0: no x flip
  run("fsl_pos", "--rotation 30 -10 -35 --components fsl");      // det > 0: FSL negates x
  // A block in the wall on the +x side, away from the image's ends.
  const Mesh mesh = box_mesh(center + Vec3(6.6, -1.0, -1.0), center + Vec3(9.4, 1.0, 1.0), 4);
  auto expected_f = [&](const Vec3& X) {
    const Vec3 p = X - center;
    const double rho = std::hypot(p.x(), p.y());
    const double t = (rho - r_endo) / (r_epi - r_endo);
    const double a = (60.0 + t * (-120.0)) * kPi / 180.0;
    const Vec3 ec = Vec3(-p.y(), p.x(), 0).normalized();
    return Vec3(std::cos(a) * ec + std::sin(a) * Vec3::UnitZ());
  };
  auto expected_s = [&](const Vec3& X) { return Vec3(X.x() - center.x(), X.y() - center.y(), 0).normalized(); };
  FiberField fields[3];
  const char* prefixes[3] = {"world", "fsl", "fsl_pos"};
  for (int m = 0; m < 3; ++m) {
    const std::string ext = m == 0 ? ".nii.gz" : ".nii";
    DtiOptions opt;
    opt.image = dir_ / (prefixes[m] + std::string("_tensor") + ext);
    opt.fa = dir_ / (prefixes[m] + std::string("_FA") + ext);
    opt.fa_min = 0.3;
    opt.components = m == 0 ? DtiOptions::WorldAxes : DtiOptions::VoxelAxes;
    fields[m] = poroheart::fibers_from_dti(mesh, opt);
    EXPECT_EQ(fields[m].filled, 0);
    expect_orthonormal(fields[m]);
    double worst_f = 0, worst_s = 0;
    for (std::size_t i = 0; i < mesh.X.size(); ++i) {
      worst_f = std::max(worst_f, axial_angle_deg(fields[m].frames[i].f, expected_f(mesh.X[i])));
      worst_s = std::max(worst_s, axial_angle_deg(fields[m].frames[i].s, expected_s(mesh.X[i])));
    }
    // The helix turns 30 degrees per mm of wall; voxels are ~0.5 mm.
    EXPECT_LT(worst_f, 3.0) << opt.image;
    EXPECT_LT(worst_s, 3.0) << opt.image;
  }
  // Reading the FSL-convention files as if they were world axes gives the wrong field.
  for (const char* prefix : {"fsl", "fsl_pos"}) {
    DtiOptions wrong;
    wrong.image = dir_ / (prefix + std::string("_tensor.nii"));
    const FiberField bad = poroheart::fibers_from_dti(mesh, wrong);
    double worst = 0;
    for (std::size_t i = 0; i < mesh.X.size(); ++i)
      worst = std::max(worst, axial_angle_deg(bad.frames[i].f, expected_f(mesh.X[i])));
    EXPECT_GT(worst, 10.0) << prefix;
  }
}

// ================================================================================================
// VTU point / cell arrays
// ================================================================================================

TEST_F(FiberImport, VtuPointDataPerNode) {
  const Mesh mesh = box_mesh(Vec3(0, 0, 0), Vec3(2, 1, 1), 2);
  std::vector<Vec3> f, s;
  for (const auto& x : mesh.X) {
    f.push_back(2.0 * fiber_at(x));
    s.push_back(sheet_at(x));
  }
  const fs::path file = dir_ / "fibers_points.vtu";
  write_vtu(file, mesh,
            {{"fiber", 3, flatten(f)}, {"sheet", 3, flatten(s)}, {"other", 1, std::vector<double>(mesh.X.size(), 1.0)}},
            {});
  const FiberField field = poroheart::fibers_from_vtu(mesh, file);
  EXPECT_EQ(field.location, FiberField::Location::Node);
  ASSERT_EQ(field.frames.size(), mesh.X.size());
  EXPECT_EQ(field.filled, 0);
  expect_orthonormal(field);
  for (std::size_t i = 0; i < mesh.X.size(); ++i) {
    const auto expected = poroheart::orthonormal_frame(f[i], s[i]);
    EXPECT_LT((field.frames[i].f - expected.f).norm(), 1e-12);
    EXPECT_LT((field.frames[i].s - expected.s).norm(), 1e-12);
  }
  // Other array names; no sheet array: some direction orthogonal to f.
  write_vtu(file, mesh, {{"fib", 3, flatten(f)}}, {});
  const FiberField only_f = poroheart::fibers_from_vtu(mesh, file, "fib", "sheet");
  expect_orthonormal(only_f);
  for (std::size_t i = 0; i < mesh.X.size(); ++i) EXPECT_LT((only_f.frames[i].f - f[i].normalized()).norm(), 1e-12);
}

TEST_F(FiberImport, VtuCellDataPerCell) {
  const Mesh mesh = box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  std::vector<Vec3> f, s;
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const Vec3 x = mesh.X[mesh.cells.cell(c)[0]] + Vec3(0.1 * c, 0, 0);
    f.push_back(fiber_at(x));
    s.push_back(sheet_at(x));
  }
  // With 3 facet cells after the tets, as in a mesh .vtu: the cell data of the tets is used.
  for (int facets : {0, 3}) {
    SCOPED_TRACE(facets);
    std::vector<Vec3> ff = f, ss = s;
    for (int k = 0; k < facets; ++k) {
      ff.push_back(Vec3(0, 0, 1));
      ss.push_back(Vec3(1, 0, 0));
    }
    const fs::path file = dir_ / ("fibers_cells" + std::to_string(facets) + ".vtu");
    write_vtu(file, mesh, {}, {{"fiber", 3, flatten(ff)}, {"sheet", 3, flatten(ss)}}, facets);
    const FiberField field = poroheart::fibers_from_vtu(mesh, file);
    EXPECT_EQ(field.location, FiberField::Location::Cell);
    ASSERT_EQ(field.frames.size(), mesh.cells.size());
    expect_orthonormal(field);
    for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
      const auto expected = poroheart::orthonormal_frame(f[c], s[c]);
      EXPECT_LT((field.frames[c].f - expected.f).norm(), 1e-12);
      EXPECT_LT((field.frames[c].s - expected.s).norm(), 1e-12);
    }
  }
}

TEST_F(FiberImport, VtuErrorsNameTheFile) {
  const Mesh mesh = box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), 1);
  const std::size_t nn = mesh.X.size(), nc = mesh.cells.size();
  auto read = [&](const fs::path& file) { return [&mesh, file] { poroheart::fibers_from_vtu(mesh, file); }; };
  std::vector<double> good(3 * nn, 1.0);

  const fs::path missing = dir_ / "missing.vtu";
  expect_input_error(read(missing), missing, {"not found"});

  const fs::path text = dir_ / "text.vtu";
  write_text(text, "hello\n");
  expect_input_error(read(text), text, {"not a VTK XML UnstructuredGrid"});

  const fs::path no_array = dir_ / "no_array.vtu";
  write_vtu(no_array, mesh, {{"fibre_dir", 3, good}}, {{"region", 1, std::vector<double>(nc, 1.0)}});
  expect_input_error(read(no_array), no_array, {"no point or cell array named 'fiber'", "'fibre_dir'", "'region'"});

  const fs::path two_comp = dir_ / "two_comp.vtu";
  write_vtu(two_comp, mesh, {{"fiber", 2, std::vector<double>(2 * nn, 1.0)}}, {});
  expect_input_error(read(two_comp), two_comp, {"'fiber' has 2 components", "expected 3"});
  const fs::path sheet_comp = dir_ / "sheet_comp.vtu";
  write_vtu(sheet_comp, mesh, {{"fiber", 3, good}, {"sheet", 9, std::vector<double>(9 * nn, 1.0)}}, {});
  expect_input_error(read(sheet_comp), sheet_comp, {"'sheet' has 9 components", "expected 3"});

  // Another mesh: count mismatch (both numbers), and same count but other positions.
  const Mesh other = box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), 2);
  const fs::path wrong_count = dir_ / "wrong_count.vtu";
  write_vtu(wrong_count, other, {{"fiber", 3, std::vector<double>(3 * other.X.size(), 1.0)}}, {});
  expect_input_error(read(wrong_count), wrong_count,
                     {std::to_string(other.X.size()) + " points", std::to_string(nn) + " nodes"});
  const fs::path wrong_cells = dir_ / "wrong_cells.vtu";
  write_vtu(wrong_cells, other, {}, {{"fiber", 3, std::vector<double>(3 * other.cells.size(), 1.0)}});
  expect_input_error(read(wrong_cells), wrong_cells,
                     {std::to_string(other.cells.size()) + " cells", "mesh has " + std::to_string(nc) + " cells"});
  Mesh moved = mesh;
  moved.X[5].x() += 0.25;
  const fs::path moved_file = dir_ / "moved.vtu";
  write_vtu(moved_file, moved, {{"fiber", 3, good}}, {});
  expect_input_error(read(moved_file), moved_file, {"point 5 is at", "same mesh"});

  // Zero and non-finite vectors, with their index.
  std::vector<double> zero = good;
  zero[3 * 4 + 0] = zero[3 * 4 + 1] = zero[3 * 4 + 2] = 0.0;
  const fs::path zero_file = dir_ / "zero.vtu";
  write_vtu(zero_file, mesh, {{"fiber", 3, zero}}, {});
  expect_input_error(read(zero_file), zero_file, {"point 4 is a zero vector"});
  std::vector<double> nan(3 * nc, 1.0);
  nan[3 * 2 + 1] = std::numeric_limits<double>::quiet_NaN();
  const fs::path nan_file = dir_ / "nan.vtu";
  write_vtu(nan_file, mesh, {}, {{"fiber", 3, std::vector<double>(3 * nc, 1.0)}, {"sheet", 3, nan}});
  expect_input_error(read(nan_file), nan_file, {"array 'sheet': cell 2 has a non-finite value"});
  std::vector<double> inf = good;
  inf[3 * 7 + 2] = std::numeric_limits<double>::infinity();
  const fs::path inf_file = dir_ / "inf.vtu";
  write_vtu(inf_file, mesh, {{"fiber", 3, inf}}, {});
  expect_input_error(read(inf_file), inf_file, {"point 7 has a non-finite value"});
}

// ================================================================================================
// openCARP .lon
// ================================================================================================

TEST_F(FiberImport, LonOneAndTwoDirections) {
  const Mesh mesh = box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), 1);  // 6 cells
  std::vector<Vec3> f, s;
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    f.push_back(Vec3(1.0, 0.1 * c, -0.2));
    s.push_back(Vec3(0.05 * c, 1.0, 0.3));
  }
  for (int ndir : {1, 2}) {
    SCOPED_TRACE(ndir);
    std::ostringstream os;
    os.precision(17);
    os << ndir << "\n";
    for (std::size_t c = 0; c < f.size(); ++c) {
      os << f[c].x() << " " << f[c].y() << " " << f[c].z();
      if (ndir == 2) os << "\t" << s[c].x() << " " << s[c].y() << " " << s[c].z();
      os << "\n";
    }
    os << "\n";  // a trailing blank line is fine
    const fs::path file = dir_ / ("f" + std::to_string(ndir) + ".lon");
    write_text(file, os.str());
    const FiberField field = poroheart::fibers_from_lon(mesh, file);
    EXPECT_EQ(field.location, FiberField::Location::Cell);
    ASSERT_EQ(field.frames.size(), mesh.cells.size());
    expect_orthonormal(field);
    for (std::size_t c = 0; c < f.size(); ++c) {
      EXPECT_LT((field.frames[c].f - f[c].normalized()).norm(), 1e-14);
      if (ndir == 2) {
        EXPECT_LT((field.frames[c].s - poroheart::orthonormal_frame(f[c], s[c]).s).norm(), 1e-14);
      } else {
        EXPECT_NEAR(field.frames[c].s.dot(f[c]), 0.0, 1e-12);
      }
    }
  }
}

TEST_F(FiberImport, LonErrorsNameFileAndLine) {
  const Mesh mesh = box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), 1);  // 6 cells
  auto lon = [&](const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    write_text(file, text);
    return file;
  };
  auto read = [&](const fs::path& file) { return [&mesh, file] { poroheart::fibers_from_lon(mesh, file); }; };
  const std::string six1 = "1 0 0\n1 0 0\n1 0 0\n1 0 0\n1 0 0\n1 0 0\n";

  const fs::path missing = dir_ / "missing.lon";
  expect_input_error(read(missing), missing, {"not found"});
  fs::path f = lon("header3.lon", "3\n" + six1);
  expect_input_error(read(f), f, {":1: bad header '3'", "1 (fiber only) or 2"});
  f = lon("header_text.lon", "fibers\n" + six1);
  expect_input_error(read(f), f, {":1: bad header"});
  f = lon("empty.lon", "");
  expect_input_error(read(f), f, {"empty file"});
  f = lon("count.lon", "2\n1 0 0 0 1 0\n1 0 0 0 1 0\n1 0 0 0 1\n");
  expect_input_error(read(f), f, {":4: element 2 has 5 numbers; expected 6"});
  f = lon("count1.lon", "1\n1 0 0\n1 0 0 0 1 0\n");
  expect_input_error(read(f), f, {":3: element 1 has 6 numbers; expected 3"});
  f = lon("few.lon", "1\n1 0 0\n1 0 0\n");
  expect_input_error(read(f), f, {"too few lines", "2 elements", "6 cells"});
  f = lon("many.lon", "1\n" + six1 + "1 0 0\n");
  expect_input_error(read(f), f, {":8: more lines than the mesh's 6 cells"});
  f = lon("zero.lon", "1\n1 0 0\n1 0 0\n0 0 0\n1 0 0\n1 0 0\n1 0 0\n");
  expect_input_error(read(f), f, {":4: element 2: fiber direction is a zero vector"});
  f = lon("zero_sheet.lon", "2\n1 0 0 0 0 0\n");
  expect_input_error(read(f), f, {":2: element 0: sheet direction is a zero vector"});
  f = lon("nan.lon", "1\n1 0 0\n1 0 0\n1 0 0\n1 0 0\nnan 0 1\n1 0 0\n");
  expect_input_error(read(f), f, {":6: element 4: fiber direction", "not finite"});
  f = lon("word.lon", "1\n1 0 0\n1 x 0\n");
  expect_input_error(read(f), f, {":3: element 1: 'x' is not a number"});
}
