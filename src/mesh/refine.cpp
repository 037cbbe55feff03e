#include "mesh/refine.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "core/errors.hpp"

namespace poroheart {
namespace {

using Key = std::array<std::int64_t, 2>;  // an edge by the ids of its ends in the file, lower first

struct Edge {
  Key key;
  std::size_t cell;  // a cell of the part that has the edge, and the edge's corners in it (a: the lower id)
  int a, b;
};

// A cell's corners, then the mid nodes of its edges in mid_edge_corners' order (Tet10 / Tri6).
constexpr std::array<std::array<int, 4>, 4> kCornerTets{{{0, 4, 6, 7}, {4, 1, 5, 8}, {6, 5, 2, 9}, {7, 8, 9, 3}}};
// The inner octahedron's three diagonals (m01-m23, m02-m13, m03-m12) and, for each, the four other
// mid nodes in a cycle around it.
constexpr std::array<std::array<int, 2>, 3> kDiagonals{{{4, 9}, {6, 8}, {7, 5}}};
constexpr std::array<std::array<int, 4>, 3> kCycles{{{6, 7, 8, 5}, {4, 5, 9, 7}, {4, 6, 9, 8}}};
constexpr std::array<std::array<int, 3>, 4> kTriangles{{{0, 3, 5}, {3, 1, 4}, {5, 4, 2}, {3, 4, 5}}};
constexpr std::array<std::array<int, 2>, 2> kSegments{{{0, 2}, {2, 1}}};

// send[q] to rank q; returns what each rank sent here (collective).
std::vector<std::vector<std::int64_t>> send_to_ranks(const std::vector<std::vector<std::int64_t>>& send, MPI_Comm comm) {
  const int ranks = static_cast<int>(send.size());
  std::vector<int> send_n(ranks), recv_n(ranks), send_at(ranks, 0), recv_at(ranks, 0);
  std::vector<std::int64_t> out;
  for (int q = 0; q < ranks; ++q) {
    send_n[q] = static_cast<int>(send[q].size());
    send_at[q] = static_cast<int>(out.size());
    out.insert(out.end(), send[q].begin(), send[q].end());
  }
  MPI_Alltoall(send_n.data(), 1, MPI_INT, recv_n.data(), 1, MPI_INT, comm);
  int total = 0;
  for (int q = 0; q < ranks; ++q) {
    recv_at[q] = total;
    total += recv_n[q];
  }
  std::vector<std::int64_t> in(static_cast<std::size_t>(total));
  MPI_Alltoallv(out.data(), send_n.data(), send_at.data(), MPI_INT64_T, in.data(), recv_n.data(), recv_at.data(),
                MPI_INT64_T, comm);
  std::vector<std::vector<std::int64_t>> received(ranks);
  for (int q = 0; q < ranks; ++q) received[q].assign(in.begin() + recv_at[q], in.begin() + recv_at[q] + recv_n[q]);
  return received;
}

// The part's edges, each once, in the order of their keys.
std::vector<Edge> part_edges(const Mesh& mesh) {
  const auto table = mid_edge_corners(mesh.cells.type == CellType::Tet4 ? CellType::Tet10 : CellType::Tri6);
  std::vector<Edge> edges;
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const auto cell = mesh.cells.cell(c);
    for (const auto& [a, b] : table) {
      const std::int64_t ga = mesh.global_node[cell[a]], gb = mesh.global_node[cell[b]];
      edges.push_back(ga < gb ? Edge{{ga, gb}, c, a, b} : Edge{{gb, ga}, c, b, a});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return x.key < y.key; });
  edges.erase(std::unique(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) { return x.key == y.key; }),
              edges.end());
  return edges;
}

std::size_t edge_index(const std::vector<Edge>& edges, const Key& key) {
  const auto it = std::lower_bound(edges.begin(), edges.end(), key, [](const Edge& e, const Key& k) { return e.key < k; });
  return static_cast<std::size_t>(it - edges.begin());
}

// New nodes at the midpoints of the part's edges of a linear mesh: their coordinates, ids, owners
// and indices in their owners' parts (collective). Returns the part's edges (new node i: edges[i]).
std::vector<Edge> add_edge_nodes(const Mesh& coarse, Mesh& fine, MPI_Comm comm) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const std::vector<Edge> edges = part_edges(coarse);
  const auto n_coarse = static_cast<std::int64_t>(coarse.X.size());
  auto owner = [&](const Edge& e) { return coarse.node_owner[coarse.cells.cell(e.cell)[e.a]]; };

  // Each owner counts the edges whose lower end it owns (it holds all of them); the counts, summed
  // in the order of the ends' ids over ranks holding blocks of ids, give each end its first new id.
  const std::int64_t G = coarse.global_nodes;
  std::vector<std::int64_t> block_start(static_cast<std::size_t>(ranks) + 1);
  for (int q = 0; q <= ranks; ++q) block_start[q] = G * q / ranks;
  auto block_of = [&](std::int64_t id) {
    return static_cast<int>(std::upper_bound(block_start.begin(), block_start.end(), id) - block_start.begin()) - 1;
  };
  std::vector<std::size_t> group_begin;  // my owned ends' runs of edges in `edges`
  std::vector<std::vector<std::int64_t>> counts(ranks);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].key[0] == edges[i].key[0]) ++j;
    if (owner(edges[i]) == rank) {
      group_begin.push_back(i);
      counts[block_of(edges[i].key[0])].insert(counts[block_of(edges[i].key[0])].end(),
                                               {edges[i].key[0], static_cast<std::int64_t>(j - i)});
    }
    i = j;
  }
  const auto in_block = send_to_ranks(counts, comm);
  std::vector<std::int64_t> first(static_cast<std::size_t>(block_start[rank + 1] - block_start[rank]), 0);
  for (const auto& from : in_block)
    for (std::size_t k = 0; k < from.size(); k += 2) first[from[k] - block_start[rank]] = from[k + 1];
  std::int64_t sum = 0, before = 0;
  for (auto& v : first) {
    const std::int64_t n = v;
    v = sum;
    sum += n;
  }
  MPI_Exscan(&sum, &before, 1, MPI_INT64_T, MPI_SUM, comm);
  if (rank == 0) before = 0;
  std::int64_t total = 0;
  MPI_Allreduce(&sum, &total, 1, MPI_INT64_T, MPI_SUM, comm);
  std::vector<std::vector<std::int64_t>> firsts(ranks);
  for (int q = 0; q < ranks; ++q)
    for (std::size_t k = 0; k < in_block[q].size(); k += 2)
      firsts[q].push_back(G + before + first[in_block[q][k] - block_start[rank]]);
  const auto my_firsts = send_to_ranks(firsts, comm);

  const std::size_t n_new = edges.size();
  std::vector<std::int64_t> id(n_new, -1), index(n_new, -1);
  std::vector<std::size_t> at(ranks, 0);
  for (auto g : group_begin) {
    const int q = block_of(edges[g].key[0]);
    const std::int64_t start = my_firsts[q][at[q]++];
    for (std::size_t i = g; i < n_new && edges[i].key[0] == edges[g].key[0]; ++i) {
      id[i] = start + static_cast<std::int64_t>(i - g);
      index[i] = n_coarse + static_cast<std::int64_t>(i);
    }
  }
  // The other new nodes of my part: their ids and indices from their owners.
  std::vector<std::vector<std::int64_t>> asked(ranks);
  for (const Edge& e : edges)
    if (owner(e) != rank) asked[owner(e)].insert(asked[owner(e)].end(), e.key.begin(), e.key.end());
  const auto questions = send_to_ranks(asked, comm);
  std::vector<std::vector<std::int64_t>> answers(ranks);
  for (int q = 0; q < ranks; ++q)
    for (std::size_t k = 0; k < questions[q].size(); k += 2) {
      const std::size_t i = edge_index(edges, {questions[q][k], questions[q][k + 1]});
      answers[q].insert(answers[q].end(), {id[i], index[i]});
    }
  const auto replies = send_to_ranks(answers, comm);
  std::fill(at.begin(), at.end(), 0);
  for (std::size_t i = 0; i < n_new; ++i) {
    const int q = owner(edges[i]);
    if (q != rank) {
      id[i] = replies[q][at[q]++];
      index[i] = replies[q][at[q]++];
    }
    const auto cell = coarse.cells.cell(edges[i].cell);
    fine.X.push_back(0.5 * (coarse.X[cell[edges[i].a]] + coarse.X[cell[edges[i].b]]));
    fine.global_node.push_back(id[i]);
    fine.node_owner.push_back(q);
    fine.owner_index.push_back(index[i]);
  }
  fine.global_nodes = G + total;
  return edges;
}

double volume(const Mesh& m, const std::array<std::int64_t, 4>& t) {
  return (m.X[t[1]] - m.X[t[0]]).cross(m.X[t[2]] - m.X[t[0]]).dot(m.X[t[3]] - m.X[t[0]]) / 6.0;
}

// The eight children of a tetrahedron with corners and mid nodes v (Tet10 order), oriented as it is.
void split_tetrahedron(const Mesh& fine, const std::array<std::int64_t, 10>& v, std::vector<std::int64_t>& out) {
  const bool positive = volume(fine, {v[0], v[1], v[2], v[3]}) > 0.0;
  auto add = [&](std::array<std::int64_t, 4> t) {
    if ((volume(fine, t) > 0.0) != positive) std::swap(t[2], t[3]);
    out.insert(out.end(), t.begin(), t.end());
  };
  for (const auto& t : kCornerTets) add({v[t[0]], v[t[1]], v[t[2]], v[t[3]]});
  std::size_t d = 0;  // the shortest diagonal gives the best-shaped children
  for (std::size_t k = 1; k < 3; ++k)
    if ((fine.X[v[kDiagonals[k][0]]] - fine.X[v[kDiagonals[k][1]]]).norm() <
        (fine.X[v[kDiagonals[d][0]]] - fine.X[v[kDiagonals[d][1]]]).norm())
      d = k;
  for (int i = 0; i < 4; ++i)
    add({v[kDiagonals[d][0]], v[kDiagonals[d][1]], v[kCycles[d][i]], v[kCycles[d][(i + 1) % 4]]});
}

}  // namespace

Refinement refine_uniformly(const Mesh& coarse, MPI_Comm comm) {
  const CellType type = coarse.cells.type;
  const bool tets = type == CellType::Tet4 || type == CellType::Tet10;
  if (!tets && type != CellType::Tri3 && type != CellType::Tri6)
    throw InputError(coarse.source + ": only tetrahedra and triangles can be refined, and this mesh has " +
                     std::string(cell_name(type)) + " cells");
  const bool quadratic = type == CellType::Tet10 || type == CellType::Tri6;
  const int nc = corner_count(type), ne = tets ? 6 : 3;
  Refinement r;
  r.children = tets ? 8 : 4;
  Mesh& fine = r.mesh;
  fine.dim = coarse.dim;
  fine.region_names = coarse.region_names;
  fine.surface_names = coarse.surface_names;
  fine.source = coarse.source;
  fine.X = coarse.X;
  fine.global_node = coarse.global_node;
  fine.node_owner = coarse.node_owner;
  fine.owner_index = coarse.owner_index;
  fine.global_nodes = coarse.global_nodes;
  fine.global_cells = coarse.global_cells * r.children;

  // The mid node of each edge: a quadratic cell's own, else a new one.
  std::vector<Edge> edges;
  if (!quadratic) {
    edges = add_edge_nodes(coarse, fine, comm);
    for (const Edge& e : edges) r.new_nodes.push_back({e.cell, e.a, e.b});
  }
  const auto n_coarse = static_cast<std::int64_t>(coarse.X.size());
  auto mid = [&](std::span<const std::int64_t> nodes, int corners, int e, int a, int b) {
    if (quadratic) return nodes[corners + e];
    const std::int64_t ga = coarse.global_node[nodes[a]], gb = coarse.global_node[nodes[b]];
    return n_coarse + static_cast<std::int64_t>(edge_index(edges, {std::min(ga, gb), std::max(ga, gb)}));
  };
  const auto table = mid_edge_corners(tets ? CellType::Tet10 : CellType::Tri6);

  fine.cells.type = linear_type(type);
  for (std::size_t c = 0; c < coarse.cells.size(); ++c) {
    const auto cell = coarse.cells.cell(c);
    std::array<std::int64_t, 10> v{};
    for (int a = 0; a < nc; ++a) v[a] = cell[a];
    for (int e = 0; e < ne; ++e) v[nc + e] = mid(cell, nc, e, table[e][0], table[e][1]);
    if (tets) {
      split_tetrahedron(fine, v, fine.cells.nodes);
    } else {
      for (const auto& t : kTriangles) fine.cells.nodes.insert(fine.cells.nodes.end(), {v[t[0]], v[t[1]], v[t[2]]});
    }
    for (int k = 0; k < r.children; ++k) {
      fine.cells.tags.push_back(coarse.cells.tags[c]);
      fine.cell_rank.push_back(coarse.cell_rank[c]);
      fine.global_cell.push_back(coarse.global_cell[c] * r.children + k);
    }
  }

  fine.facets.type = linear_type(coarse.facets.type);
  const int fc = corner_count(coarse.facets.type);
  const auto facet_table = mid_edge_corners(tets ? CellType::Tri6 : CellType::Line3);
  for (std::size_t f = 0; f < coarse.facets.size(); ++f) {
    const auto facet = coarse.facets.cell(f);
    std::array<std::int64_t, 6> v{};
    for (int a = 0; a < fc; ++a) v[a] = facet[a];
    for (std::size_t e = 0; e < facet_table.size(); ++e)
      v[fc + e] = mid(facet, fc, static_cast<int>(e), facet_table[e][0], facet_table[e][1]);
    if (tets) {
      for (const auto& t : kTriangles) fine.facets.nodes.insert(fine.facets.nodes.end(), {v[t[0]], v[t[1]], v[t[2]]});
    } else {
      for (const auto& s : kSegments) fine.facets.nodes.insert(fine.facets.nodes.end(), {v[s[0]], v[s[1]]});
    }
    for (int k = 0; k < (tets ? 4 : 2); ++k) fine.facets.tags.push_back(coarse.facets.tags[f]);
  }
  return r;
}

std::vector<double> refined_node_values(const Mesh& coarse, const Refinement& r, const std::vector<double>& values) {
  std::vector<double> out(values);
  for (const auto& n : r.new_nodes) {
    const auto cell = coarse.cells.cell(n.cell);
    out.push_back(0.5 * (values[cell[n.a]] + values[cell[n.b]]));
  }
  return out;
}

std::pair<std::size_t, Eigen::VectorXd> child_holding(const Mesh& fine, int children, std::size_t cell,
                                                     const Eigen::Vector3d& X) {
  const int dim = fine.dim, nn = dim + 1;
  std::pair<std::size_t, Eigen::VectorXd> best{0, Eigen::VectorXd()};
  double best_min = -1e300;
  for (int k = 0; k < children; ++k) {
    const std::size_t c = cell * static_cast<std::size_t>(children) + static_cast<std::size_t>(k);
    const auto nodes = fine.cells.cell(c);
    Eigen::MatrixXd J(dim, dim);
    for (int a = 1; a < nn; ++a) J.col(a - 1) = (fine.X[nodes[a]] - fine.X[nodes[0]]).head(dim);
    const Eigen::VectorXd xi = J.partialPivLu().solve((X - fine.X[nodes[0]]).head(dim));
    Eigen::VectorXd N(nn);
    N(0) = 1.0 - xi.sum();
    N.tail(dim) = xi;
    if (N.minCoeff() > best_min) {
      best_min = N.minCoeff();
      best = {c, N};
    }
  }
  return best;
}

}  // namespace poroheart
