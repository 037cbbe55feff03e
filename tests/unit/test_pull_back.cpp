// Fibers pulled back to an unloaded reference (fibers/pull_back.hpp): under a homogeneous map
// x = A X every frame's fibre is A^-1 f normalised, its sheet what Gram-Schmidt leaves of A^-1 s.
#include <gtest/gtest.h>
#include <mpi.h>

#include <filesystem>

#include "fibers/pull_back.hpp"
#include "mesh/read_mesh.hpp"

using namespace poroheart;

namespace {

Mesh unit_box_tets() {
  const auto dir = std::filesystem::temp_directory_path() / "poroheart_pull_back";
  std::filesystem::create_directories(dir);
  const auto file = dir / "box.msh";
  generate_mesh(std::filesystem::path(PORO_SOURCE_DIR) / "meshes" / "unit_box.geo", {{"n", 2.0}, {"hex", 0.0}}, 1, file);
  Mesh m = read_mesh(file);
  keep_whole(m);
  return m;
}

const Eigen::Matrix3d kA{{1.1, 0.2, 0.0}, {-0.1, 0.9, 0.3}, {0.05, 0.0, 1.2}};

void expect_pulled_back(const FiberField& imaged, const FiberField& pulled) {
  ASSERT_EQ(pulled.frames.size(), imaged.frames.size());
  for (std::size_t i = 0; i < imaged.frames.size(); ++i) {
    const Vec3 f = kA.inverse() * imaged.frames[i].f, s = kA.inverse() * imaged.frames[i].s;
    const Vec3 f0 = f.normalized(), s0 = (s - s.dot(f0) * f0).normalized();
    EXPECT_LT((pulled.frames[i].f - f0).norm(), 1e-12);
    EXPECT_LT((pulled.frames[i].s - s0).norm(), 1e-12);
    EXPECT_LT((pulled.frames[i].n - f0.cross(s0)).norm(), 1e-12);
  }
}

}  // namespace

TEST(PullBack, HomogeneousMapNodeAndCellFrames) {
  const Mesh mesh = unit_box_tets();
  std::vector<Eigen::Vector3d> imaged;
  for (const auto& X : mesh.X) imaged.push_back(kA * X);
  const NodeExchange nodes(mesh, MPI_COMM_SELF);
  FiberField by_node;
  by_node.location = FiberField::Location::Node;
  for (const auto& X : mesh.X) by_node.frames.push_back(orthonormal_frame(Vec3(1.0, X.y(), 0.2), Vec3(0.0, 1.0, X.x())));
  expect_pulled_back(by_node, pulled_back_fibers(by_node, mesh, imaged, nodes));
  FiberField by_cell;
  by_cell.location = FiberField::Location::Cell;
  for (std::size_t c = 0; c < mesh.cells.size(); ++c)
    by_cell.frames.push_back(orthonormal_frame(Vec3(1.0, 0.1 * static_cast<double>(c % 7), 0.0), Vec3::UnitZ()));
  expect_pulled_back(by_cell, pulled_back_fibers(by_cell, mesh, imaged, nodes));
}

TEST(PullBack, IdentityKeepsTheFrames) {
  const Mesh mesh = unit_box_tets();
  const NodeExchange nodes(mesh, MPI_COMM_SELF);
  FiberField field;
  field.location = FiberField::Location::Node;
  for (const auto& X : mesh.X) field.frames.push_back(orthonormal_frame(Vec3(1.0, X.z(), 0.0), Vec3::UnitZ()));
  const FiberField same = pulled_back_fibers(field, mesh, mesh.X, nodes);
  for (std::size_t i = 0; i < field.frames.size(); ++i) EXPECT_LT((same.frames[i].f - field.frames[i].f).norm(), 1e-14);
}
