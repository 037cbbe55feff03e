#include "mesh/partition.hpp"

#include <algorithm>
#include <numeric>

#include "mesh/topology.hpp"

namespace poroheart {
namespace {

void bisect(const std::vector<Eigen::Vector3d>& centroid, std::vector<std::int64_t>::iterator begin,
            std::vector<std::int64_t>::iterator end, int first_part, int parts, std::vector<int>& out) {
  if (parts == 1) {
    for (auto it = begin; it != end; ++it) out[*it] = first_part;
    return;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (auto it = begin; it != end; ++it) {
    lo = lo.cwiseMin(centroid[*it]);
    hi = hi.cwiseMax(centroid[*it]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int left_parts = parts / 2;
  const auto count = std::distance(begin, end);
  const auto mid = begin + count * left_parts / parts;
  // Ties broken by cell id, so every rank computes the same partition.
  std::nth_element(begin, mid, end, [&](std::int64_t a, std::int64_t b) {
    const double ca = centroid[a][axis], cb = centroid[b][axis];
    return ca < cb || (ca == cb && a < b);
  });
  bisect(centroid, begin, mid, first_part, left_parts, out);
  bisect(centroid, mid, end, first_part + left_parts, parts - left_parts, out);
}

}  // namespace

std::vector<int> partition_cells(const Mesh& mesh, int parts) {
  const std::size_t n = mesh.cells.size();
  std::vector<int> owner(n, 0);
  if (parts <= 1 || n == 0) return owner;
  std::vector<Eigen::Vector3d> centroid(n);
  for (std::size_t i = 0; i < n; ++i) centroid[i] = cell_centroid(mesh, i);
  std::vector<std::int64_t> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  bisect(centroid, ids.begin(), ids.end(), 0, parts, owner);
  return owner;
}

}  // namespace poroheart
