#include "coupling/mortar_integration.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "fem/quadrature.hpp"
#include "fem/reference_element.hpp"

namespace poroheart {
namespace {

using Point2 = Eigen::Vector2d;
using Polygon = std::vector<Point2>;

constexpr int kSegmentDegree = 6;  // Phi_j N_l of bilinear facets, and the inverse maps' curvature

// The auxiliary plane of a slave facet: its centre, normal and in-plane axes (2D: one axis, the
// line's direction); the same normal rule on both sides, so facing facets have opposite normals.
struct Plane {
  Vec3 c = Vec3::Zero(), n = Vec3::Zero(), e1 = Vec3::Zero(), e2 = Vec3::Zero();
  Point2 coords(const Vec3& x) const { return {(x - c).dot(e1), (x - c).dot(e2)}; }
};

Vec3 facet_normal(const MortarFacet& f) {
  Vec3 n;
  if (f.type == CellType::Line2) {
    const Vec3 t = f.X[1] - f.X[0];
    n = Vec3(t.y(), -t.x(), 0.0);
  } else if (f.type == CellType::Tri3) {
    n = (f.X[1] - f.X[0]).cross(f.X[2] - f.X[0]);
  } else {
    n = (f.X[2] - f.X[0]).cross(f.X[3] - f.X[1]);
  }
  return n.normalized();
}

Plane plane_of(const MortarFacet& f) {
  Plane p;
  for (int a = 0; a < f.size(); ++a) p.c += f.X[a] / f.size();
  p.n = facet_normal(f);
  const Vec3 t = f.X[1] - f.X[0];
  p.e1 = (t - t.dot(p.n) * p.n).normalized();
  p.e2 = f.type == CellType::Line2 ? Vec3::Zero() : Vec3(p.n.cross(p.e1));
  return p;
}

double signed_area(const Polygon& P) {
  double a = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Point2& p = P[i];
    const Point2& q = P[(i + 1) % P.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

double cross2(const Point2& a, const Point2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Sutherland–Hodgman: the part of `subject` inside the convex, counter-clockwise `clip`. A point
// within `tol` (a length) of a clip edge's line is inside: edges of the two polygons often lie on
// one line (where the meshes share a boundary), and round-off must not put them on either side.
Polygon clip_polygon(const Polygon& subject, const Polygon& clip, double tol) {
  Polygon out = subject;
  for (std::size_t e = 0; e < clip.size() && !out.empty(); ++e) {
    const Point2 a = clip[e], b = clip[(e + 1) % clip.size()];
    const double length = (b - a).norm();
    auto distance = [&](const Point2& p) { return cross2(b - a, p - a) / length; };  // > 0: inside
    const Polygon in = out;
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Point2 p = in[i], q = in[(i + 1) % in.size()];
      const double dp = distance(p), dq = distance(q);
      const bool p_in = dp >= -tol, q_in = dq >= -tol;
      if (p_in) out.push_back(p);
      if (p_in != q_in) out.push_back(p + std::clamp(dp / (dp - dq), 0.0, 1.0) * (q - p));
    }
  }
  return out;
}

// The facet's nodes in plane coordinates, as rows (z = 0) for reference_coordinates.
Eigen::MatrixXd projected_nodes(const MortarFacet& f, const Plane& p) {
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(f.size(), 3);
  for (int a = 0; a < f.size(); ++a) X.row(a).head<2>() = p.coords(f.X[a]).transpose();
  return X;
}

// The facet's reference coordinates of plane point x (false if the inverse map fails).
bool facet_coordinates(const MortarFacet& f, const Eigen::MatrixXd& projected, const Point2& x, Eigen::Vector3d& xi) {
  if (f.type == CellType::Line2) {
    const double s0 = projected(0, 0), s1 = projected(1, 0);
    xi = Eigen::Vector3d((x.x() - s0) / (s1 - s0), 0.0, 0.0);
    return true;
  }
  return reference_coordinates(f.type, projected, Eigen::Vector3d(x.x(), x.y(), 0.0), xi);
}

// The area element of the facet at xi: its own (|dX/dxi1 x dX/dxi2|, or |dX/dxi| of a line)
// over that of its projection onto the plane.
double area_ratio(const MortarFacet& f, const Eigen::MatrixXd& projected, const Eigen::Vector3d& xi) {
  const ShapeValues s = shape_functions(f.type, xi);
  Eigen::MatrixXd X(f.size(), 3);
  for (int a = 0; a < f.size(); ++a) X.row(a) = f.X[a].transpose();
  const Eigen::MatrixXd T = X.transpose() * s.dN, t = projected.transpose() * s.dN;  // 3 x dim
  if (f.type == CellType::Line2) return T.col(0).norm() / t.col(0).norm();
  const Vec3 own = Vec3(T.col(0)).cross(Vec3(T.col(1))), flat = Vec3(t.col(0)).cross(Vec3(t.col(1)));
  return own.norm() / flat.norm();
}

// The dual basis of a slave facet: Phi = A N with A = D_e M_e^-1 (its own geometry).
Eigen::MatrixXd dual_coefficients(const MortarFacet& f) {
  const int n = f.size();
  const QuadratureRule& rule = quadrature(f.type, 4);
  Eigen::MatrixXd X(n, 3);
  for (int a = 0; a < n; ++a) X.row(a) = f.X[a].transpose();
  Eigen::MatrixXd Me = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd De = Eigen::VectorXd::Zero(n);
  for (std::size_t q = 0; q < rule.weights.size(); ++q) {
    const ShapeValues s = shape_functions(f.type, rule.points[q]);
    const Eigen::MatrixXd T = X.transpose() * s.dN;
    const double dA = f.type == CellType::Line2 ? T.col(0).norm() : Vec3(T.col(0)).cross(Vec3(T.col(1))).norm();
    Me += rule.weights[q] * dA * s.N * s.N.transpose();
    De += rule.weights[q] * dA * s.N;
  }
  return De.asDiagonal() * Me.inverse();
}

double facet_area(const MortarFacet& f) {
  const QuadratureRule& rule = quadrature(f.type, 2);
  Eigen::MatrixXd X(f.size(), 3);
  for (int a = 0; a < f.size(); ++a) X.row(a) = f.X[a].transpose();
  double area = 0.0;
  for (std::size_t q = 0; q < rule.weights.size(); ++q) {
    const Eigen::MatrixXd T = X.transpose() * shape_functions(f.type, rule.points[q]).dN;
    area += rule.weights[q] *
            (f.type == CellType::Line2 ? T.col(0).norm() : Vec3(T.col(0)).cross(Vec3(T.col(1))).norm());
  }
  return area;
}

// A point of a segment in plane coordinates, with its weight in the plane.
struct SegmentPoint {
  Point2 x;
  double w;
};

// The Gauss points of the overlap of the projections of master facet m and the slave facet
// (empty if they do not overlap).
std::vector<SegmentPoint> segment_points(const Eigen::MatrixXd& slave_proj, const Eigen::MatrixXd& master_proj,
                                         CellType type, double min_measure) {
  std::vector<SegmentPoint> points;
  if (type == CellType::Line2) {
    const double a = std::max(std::min(slave_proj(0, 0), slave_proj(1, 0)), std::min(master_proj(0, 0), master_proj(1, 0)));
    const double b = std::min(std::max(slave_proj(0, 0), slave_proj(1, 0)), std::max(master_proj(0, 0), master_proj(1, 0)));
    if (b - a <= min_measure) return points;
    const QuadratureRule& rule = quadrature(CellType::Line2, kSegmentDegree);
    for (std::size_t q = 0; q < rule.weights.size(); ++q)
      points.push_back({Point2(a + rule.points[q].x() * (b - a), 0.0), rule.weights[q] * (b - a)});
    return points;
  }
  auto polygon = [](const Eigen::MatrixXd& P) {
    Polygon poly;
    for (Eigen::Index a = 0; a < P.rows(); ++a) poly.emplace_back(P(a, 0), P(a, 1));
    if (signed_area(poly) < 0.0) std::reverse(poly.begin(), poly.end());
    return poly;
  };
  const Polygon slave = polygon(slave_proj);
  double size = 0.0;
  for (const auto& p : slave) size = std::max(size, (p - slave.front()).norm());
  const Polygon cut = clip_polygon(polygon(master_proj), slave, 1e-10 * size);
  if (cut.size() < 3 || signed_area(cut) <= min_measure) return points;
  Point2 centre = Point2::Zero();
  for (const auto& p : cut) centre += p / static_cast<double>(cut.size());
  const QuadratureRule& rule = quadrature(CellType::Tri3, kSegmentDegree);
  for (std::size_t i = 0; i < cut.size(); ++i) {
    const Point2 b = cut[i] - centre, c = cut[(i + 1) % cut.size()] - centre;
    const double twice_area = cross2(b, c);
    if (twice_area <= 0.0) continue;
    for (std::size_t q = 0; q < rule.weights.size(); ++q)
      points.push_back({centre + rule.points[q].x() * b + rule.points[q].y() * c, rule.weights[q] * twice_area});
  }
  return points;
}

// The master facets in the cells of a uniform grid (cell size: the largest extent of a master
// facet), so that each slave facet visits only the facets of the cells its box touches, and never
// more than all of them.
class FacetGrid {
 public:
  FacetGrid(const std::vector<Vec3>& lo, const std::vector<Vec3>& hi) : seen_(lo.size(), 0) {
    for (std::size_t k = 0; k < lo.size(); ++k) cell_ = std::max(cell_, (hi[k] - lo[k]).maxCoeff());
    cell_ = std::max(cell_, 1e-9);
    for (std::size_t k = 0; k < lo.size(); ++k) {
      const auto a = index(lo[k]), b = index(hi[k]);
      for (auto i = a[0]; i <= b[0]; ++i)
        for (auto j = a[1]; j <= b[1]; ++j)
          for (auto l = a[2]; l <= b[2]; ++l) cells_[key(i, j, l)].push_back(k);
    }
  }
  // The facets of the cells that the box [lo, hi] touches, each once.
  const std::vector<std::size_t>& near(const Vec3& lo, const Vec3& hi) {
    ++stamp_;
    found_.clear();
    auto take = [&](const std::vector<std::size_t>& facets) {
      for (std::size_t k : facets)
        if (seen_[k] != stamp_) seen_[k] = stamp_, found_.push_back(k);
    };
    double span = 1.0;
    for (int d = 0; d < 3; ++d) span *= std::floor(hi[d] / cell_) - std::floor(lo[d] / cell_) + 1.0;
    if (span > static_cast<double>(cells_.size())) {  // a box over more cells than hold facets
      for (const auto& [k, facets] : cells_) take(facets);
      return found_;
    }
    const auto a = index(lo), b = index(hi);
    for (auto i = a[0]; i <= b[0]; ++i)
      for (auto j = a[1]; j <= b[1]; ++j)
        for (auto l = a[2]; l <= b[2]; ++l)
          if (const auto it = cells_.find(key(i, j, l)); it != cells_.end()) take(it->second);
    return found_;
  }

 private:
  double cell_ = 0.0;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
  std::vector<std::size_t> seen_, found_;
  std::size_t stamp_ = 0;
  std::array<std::int64_t, 3> index(const Vec3& x) const {
    return {static_cast<std::int64_t>(std::floor(x[0] / cell_)), static_cast<std::int64_t>(std::floor(x[1] / cell_)),
            static_cast<std::int64_t>(std::floor(x[2] / cell_))};
  }
  // A hash of the cell (a collision only adds candidates: their boxes are tested after).
  static std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t l) {
    return (static_cast<std::uint64_t>(i) * 73856093u) ^ (static_cast<std::uint64_t>(j) * 19349663u) ^
           (static_cast<std::uint64_t>(l) * 83492791u);
  }
};

}  // namespace

MortarMatrices mortar_matrices(const std::vector<MortarFacet>& slave, const std::vector<MortarFacet>& master,
                               double max_gap) {
  MortarMatrices out;
  std::vector<Vec3> master_normal, master_lo, master_hi;
  for (const auto& m : master) {
    master_normal.push_back(facet_normal(m));
    Vec3 lo = m.X[0], hi = m.X[0];
    for (int a = 1; a < m.size(); ++a) lo = lo.cwiseMin(m.X[a]), hi = hi.cwiseMax(m.X[a]);
    master_lo.push_back(lo);
    master_hi.push_back(hi);
  }
  FacetGrid grid(master_lo, master_hi);
  for (const auto& s : slave) {
    const double area = facet_area(s);
    out.slave_area += area;
    const Plane plane = plane_of(s);
    const Eigen::MatrixXd s_proj = projected_nodes(s, plane);
    const Eigen::MatrixXd A = dual_coefficients(s);
    Vec3 lo = s.X[0], hi = s.X[0];
    for (int a = 1; a < s.size(); ++a) lo = lo.cwiseMin(s.X[a]), hi = hi.cwiseMax(s.X[a]);
    lo.array() -= max_gap;
    hi.array() += max_gap;
    const double min_measure = 1e-12 * area;
    for (std::size_t k : grid.near(lo, hi)) {
      const MortarFacet& m = master[k];
      if ((master_lo[k].array() > hi.array()).any() || (master_hi[k].array() < lo.array()).any()) continue;
      if (master_normal[k].dot(plane.n) > -0.3) continue;  // not facing the slave facet
      const Eigen::MatrixXd m_proj = projected_nodes(m, plane);
      for (const SegmentPoint& p : segment_points(s_proj, m_proj, s.type, min_measure)) {
        Eigen::Vector3d xi_s, xi_m;
        if (!facet_coordinates(s, s_proj, p.x, xi_s) || !facet_coordinates(m, m_proj, p.x, xi_m)) continue;
        const Eigen::VectorXd Ns = shape_functions(s.type, xi_s).N, Nm = shape_functions(m.type, xi_m).N;
        Vec3 xs = Vec3::Zero(), xm = Vec3::Zero();
        for (int a = 0; a < s.size(); ++a) xs += Ns(a) * s.X[a];
        for (int a = 0; a < m.size(); ++a) xm += Nm(a) * m.X[a];
        if (std::abs((xm - xs).dot(plane.n)) > max_gap) continue;  // the master side is elsewhere
        const double w = p.w * area_ratio(s, s_proj, xi_s);
        const Eigen::VectorXd Phi = A * Ns;
        out.covered_area += w;
        for (int j = 0; j < s.size(); ++j) {
          out.D[s.node[j]] += w * Phi(j);
          for (int l = 0; l < m.size(); ++l) out.M[{s.node[j], m.node[l]}] += w * Phi(j) * Nm(l);
        }
      }
    }
  }
  return out;
}

}  // namespace poroheart
