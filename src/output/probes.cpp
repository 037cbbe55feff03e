#include "output/probes.hpp"

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <map>

#include "core/errors.hpp"
#include "fem/locate_point.hpp"
#include "fem/reference_element.hpp"
#include "mesh/cell_geometry.hpp"
#include "mesh/topology.hpp"

namespace poroheart {
namespace {

// Nodes on the open rim of a surface: corners of edges that belong to one facet only.
std::vector<std::int64_t> rim_nodes(const Mesh& mesh, int tag) {
  std::map<std::pair<std::int64_t, std::int64_t>, int> edge_count;
  const int nc = corner_count(mesh.facets.type);
  for (std::size_t k = 0; k < mesh.facets.size(); ++k) {
    if (mesh.facets.tags[k] != tag) continue;
    const auto f = mesh.facets.cell(k);
    for (int a = 0; a < nc; ++a) {
      auto e = std::minmax(f[a], f[(a + 1) % nc]);
      ++edge_count[{e.first, e.second}];
    }
  }
  std::vector<std::int64_t> nodes;
  for (const auto& [e, count] : edge_count)
    if (count == 1) nodes.insert(nodes.end(), {e.first, e.second});
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

}  // namespace

Probes::Probes(const Mesh& mesh, const SolidProblem& problem, std::vector<ProbeSpec> specs)
    : mesh_(mesh), problem_(problem), specs_(std::move(specs)) {
  located_.resize(specs_.size());
  surface_nodes_.resize(specs_.size());
  ring_nodes_.resize(specs_.size());
  region_nodes_.resize(specs_.size());
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const ProbeSpec& s = specs_[i];
    if (s.region) {  // the nodes of the region's cells
      for (std::size_t c = 0; c < mesh.cells.tags.size(); ++c)
        if (mesh.cells.tags[c] == *s.region)
          for (auto n : mesh.cells.cell(c)) region_nodes_[i].push_back(n);
      std::sort(region_nodes_[i].begin(), region_nodes_[i].end());
      region_nodes_[i].erase(std::unique(region_nodes_[i].begin(), region_nodes_[i].end()), region_nodes_[i].end());
    }
    if (s.kind == ProbeKind::FluidMass || s.kind == ProbeKind::ActiveTension || s.kind == ProbeKind::PressureMax ||
        s.kind == ProbeKind::PressureMin || s.kind == ProbeKind::ActivationTime || s.kind == ProbeKind::Potential ||
        s.kind == ProbeKind::StrainEnergy || s.kind == ProbeKind::KineticEnergy)
      continue;  // computed by all ranks together (`collective`)
    if (s.kind == ProbeKind::ReactionForce || s.kind == ProbeKind::FluidOutflow) {
      surface_nodes_[i] = surface_nodes(mesh, s.tag);
      continue;
    }
    if (s.kind == ProbeKind::CavityVolume) {
      ring_nodes_[i] = rim_nodes(mesh, s.tag);
      continue;
    }
    // Point probe: the cell containing the point (build_scene has checked that there is one).
    if (!locate_point(mesh, s.point, located_[i].cell, located_[i].N)) {
      std::ostringstream p;
      p << "(" << s.point.x() << ", " << s.point.y() << ", " << s.point.z() << ")";
      throw InputError("probe '" + s.name + "': the point " + p.str() + " is not inside the mesh " + mesh.source);
    }
  }
}

bool Probes::needs_reactions() const {
  for (const auto& s : specs_)
    if (s.kind == ProbeKind::ReactionForce || s.kind == ProbeKind::FluidOutflow) return true;
  return false;
}

int Probes::width(std::size_t i) const {
  switch (specs_[i].kind) {
    case ProbeKind::Position: case ProbeKind::Displacement: case ProbeKind::ReactionForce: return mesh_.dim;
    default: return 1;
  }
}

std::vector<std::string> Probes::columns() const {
  std::vector<std::string> cols;
  const char* comp[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (width(i) == 1) {
      cols.push_back(specs_[i].name);
    } else {
      for (int k = 0; k < width(i); ++k) cols.push_back(specs_[i].name + "." + comp[k]);
    }
  }
  return cols;
}

Vec3 Probes::point_value(std::size_t i, const std::vector<double>& U, bool position) const {
  const auto c = mesh_.cells.cell(located_[i].cell);
  const DofLayout& d = problem_.dofs();
  Vec3 u = Vec3::Zero();
  for (std::size_t a = 0; a < c.size(); ++a)
    for (int k = 0; k < d.ncomp; ++k) u[k] += located_[i].N[a] * U[d.u_dof[c[a]] + k];
  return position ? Vec3(specs_[i].point + u) : u;
}

double Probes::pressure_value(std::size_t i, const std::vector<double>& U) const {
  // Linear pressure on the corners: corner shape functions of the linear cell at the same xi.
  const auto c = mesh_.cells.cell(located_[i].cell);
  const DofLayout& d = problem_.dofs();
  const CellType linear = linear_type(mesh_.cells.type);
  Eigen::Vector3d xi;
  const Eigen::MatrixXd x = cell_coordinates(mesh_, located_[i].cell);
  reference_coordinates(mesh_.cells.type, x, specs_[i].point, xi);
  const Eigen::VectorXd N = shape_functions(linear, xi).N;
  double p = 0.0;
  for (int a = 0; a < corner_count(mesh_.cells.type); ++a) p += N[a] * U[d.p_dof[c[a]]];
  return p;
}

double Probes::cavity_volume(std::size_t i, const std::vector<double>& U) const {
  // V = -1/3 int_S (x - c).n da over the deformed wall surface S (n: the wall's outward
  // normal, which points into the cavity), c the centre of the open rim: the flat lid
  // closing the rim adds (x - c).n = 0 when the rim stays planar.
  const DofLayout& d = problem_.dofs();
  auto position = [&](std::int64_t n) {
    Vec3 x = mesh_.X[n];
    for (int k = 0; k < d.ncomp; ++k) x[k] += U[d.u_dof[n] + k];
    return x;
  };
  Vec3 centre = Vec3::Zero();
  for (auto n : ring_nodes_[i]) centre += position(n);
  if (!ring_nodes_[i].empty()) centre /= static_cast<double>(ring_nodes_[i].size());
  const Tabulation& tab = tabulate(mesh_.facets.type, 4);
  double volume = 0.0;
  for (std::size_t k = 0; k < mesh_.facets.size(); ++k) {
    if (mesh_.facets.tags[k] != specs_[i].tag) continue;
    const auto f = mesh_.facets.cell(k);
    Eigen::Matrix<double, Eigen::Dynamic, 3> x(f.size(), 3);
    for (std::size_t a = 0; a < f.size(); ++a) x.row(a) = (position(f[a]) - centre).transpose();
    for (std::size_t q = 0; q < tab.rule->weights.size(); ++q) {
      const Vec3 xq = x.transpose() * tab.N[q];
      const Vec3 a1 = x.transpose() * tab.dN[q].col(0), a2 = x.transpose() * tab.dN[q].col(1);
      volume -= tab.rule->weights[q] * xq.dot(a1.cross(a2)) / 3.0;
    }
  }
  return volume;
}

std::vector<double> Probes::evaluate(const std::vector<double>& U, const std::vector<double>& R,
                                     const std::vector<double>& collective, double dt) const {
  std::vector<double> out;
  const DofLayout& d = problem_.dofs();
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    switch (specs_[i].kind) {
      case ProbeKind::Position:
      case ProbeKind::Displacement: {
        const Vec3 v = point_value(i, U, specs_[i].kind == ProbeKind::Position);
        for (int k = 0; k < mesh_.dim; ++k) out.push_back(v[k]);
        break;
      }
      case ProbeKind::Pressure: out.push_back(pressure_value(i, U)); break;
      case ProbeKind::ReactionForce: {
        // The force the support exerts on the body: -(f_int - f_ext) summed over the surface.
        Vec3 f = Vec3::Zero();
        for (auto n : surface_nodes_[i])
          for (int k = 0; k < d.ncomp; ++k) f[k] -= R[d.u_dof[n] + k];
        for (int k = 0; k < mesh_.dim; ++k) out.push_back(f[k]);
        break;
      }
      case ProbeKind::CavityVolume: out.push_back(cavity_volume(i, U)); break;
      case ProbeKind::FluidMass: case ProbeKind::ActiveTension: case ProbeKind::ActivationTime:
      case ProbeKind::Potential: case ProbeKind::StrainEnergy: case ProbeKind::KineticEnergy:
        out.push_back(collective[i]);
        break;
      case ProbeKind::PressureMax: case ProbeKind::PressureMin: {
        const bool want_max = specs_[i].kind == ProbeKind::PressureMax;
        double v = want_max ? -1e300 : 1e300;
        auto take = [&](PetscInt dof) {
          if (dof >= 0) v = want_max ? std::max(v, U[dof]) : std::min(v, U[dof]);
        };
        if (specs_[i].region)
          for (auto n : region_nodes_[i]) take(d.p_dof[n]);
        else
          for (auto dof : d.p_dof) take(dof);
        out.push_back(v);
        break;
      }
      case ProbeKind::FluidOutflow: {
        // The pressure rows of the raw residual hold, at prescribed-pressure nodes, the fluid
        // volume that left through them during the step (zero at free nodes); a prescribed
        // inflow on the surface is counted from its condition.
        double volume = 0.0;
        for (auto n : surface_nodes_[i])
          if (d.p_dof[n] >= 0) volume += R[d.p_dof[n]];
        out.push_back(dt > 0.0 ? volume / dt - collective[i] : 0.0);
        break;
      }
    }
  }
  return out;
}

ProbeCsv::ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& columns)
    : file_(file), out_(file) {
  if (!out_) throw InputError(file.string() + ": cannot write the probe file");
  out_ << "time";
  for (const auto& c : columns) out_ << "," << c;
  out_ << "\n" << std::setprecision(17);
}

ProbeCsv::ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& columns, double resume_at)
    : file_(file) {
  std::vector<std::string> kept;
  {
    std::ifstream in(file);
    std::string line;
    if (in && std::getline(in, line)) {
      kept.push_back(line);  // the header
      while (std::getline(in, line))
        if (!line.empty() && std::strtod(line.c_str(), nullptr) <= resume_at * (1 + 1e-12) + 1e-300) kept.push_back(line);
    }
  }
  out_.open(file, std::ios::trunc);
  if (!out_) throw InputError(file.string() + ": cannot write the probe file");
  if (kept.empty()) {
    out_ << "time";
    for (const auto& c : columns) out_ << "," << c;
    out_ << "\n";
  }
  for (const auto& l : kept) out_ << l << "\n";
  out_ << std::setprecision(17);
  out_.flush();
}

void ProbeCsv::add(double t, const std::vector<double>& values) {
  std::ostringstream row;
  row << std::setprecision(17) << t;
  for (double v : values) row << "," << v;
  row << "\n";
  out_ << row.str();
  out_.flush();
  if (!out_) throw InputError(file_.string() + ": cannot write the probe file (disk full?)");
}

}  // namespace poroheart
