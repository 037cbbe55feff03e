// merge_bodies (mesh/merge_bodies.hpp): two meshes become one that shares no nodes, with each
// body's tags moved past the others' and its names prefixed; clashing names and cell types are
// refused.
#include "mesh/merge_bodies.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace poroheart {
namespace {

// One Tri3 cell (tag 1, region "body") with one tagged Line2 facet (tag 2, surface "edge").
Mesh triangle(double x0) {
  Mesh m;
  m.dim = 2;
  m.X = {Eigen::Vector3d(x0, 0, 0), Eigen::Vector3d(x0 + 1, 0, 0), Eigen::Vector3d(x0, 1, 0)};
  m.cells.type = CellType::Tri3;
  m.cells.nodes = {0, 1, 2};
  m.cells.tags = {1};
  m.facets.type = CellType::Line2;
  m.facets.nodes = {0, 1};
  m.facets.tags = {2};
  m.region_names = {{"body", 1}};
  m.surface_names = {{"edge", 2}};
  m.source = "triangle.msh";
  return m;
}

TEST(MergeBodies, AppendsNodesAndMovesTagsAndNames) {
  std::vector<Body> bodies;
  bodies.push_back({triangle(0.0), "a_"});
  bodies.push_back({triangle(5.0), "b_"});
  const Mesh m = merge_bodies(std::move(bodies));
  ASSERT_EQ(m.X.size(), 6u);
  EXPECT_EQ(m.X[3].x(), 5.0);
  EXPECT_EQ(m.cells.nodes, (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(m.facets.nodes, (std::vector<std::int64_t>{0, 1, 3, 4}));
  EXPECT_EQ(m.cells.tags, (std::vector<int>{1, 3}));
  EXPECT_EQ(m.facets.tags, (std::vector<int>{2, 4}));
  EXPECT_EQ(m.region_names, (std::map<std::string, int>{{"a_body", 1}, {"b_body", 3}}));
  EXPECT_EQ(m.surface_names, (std::map<std::string, int>{{"a_edge", 2}, {"b_edge", 4}}));
}

TEST(MergeBodies, RefusesTheSameNameTwice) {
  std::vector<Body> bodies;
  bodies.push_back({triangle(0.0), ""});
  bodies.push_back({triangle(5.0), ""});
  try {
    merge_bodies(std::move(bodies));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the name 'body' is in two bodies' meshes"), std::string::npos) << e.what();
  }
}

TEST(MergeBodies, RefusesAnotherCellType) {
  std::vector<Body> bodies;
  bodies.push_back({triangle(0.0), "a_"});
  Mesh quad = triangle(5.0);
  quad.cells.type = CellType::Quad4;
  quad.cells.nodes = {0, 1, 2, 2};
  bodies.push_back({quad, "b_"});
  EXPECT_THROW(merge_bodies(std::move(bodies)), InputError);
}

}  // namespace
}  // namespace poroheart
