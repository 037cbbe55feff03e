#include "scene/scene.hpp"

#include <mpi.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "core/collectively.hpp"
#include "core/duration.hpp"
#include "core/errors.hpp"
#include "core/suggest.hpp"
#include "fem/locate_point.hpp"
#include "output/probes.hpp"
#include "mesh/read_mesh.hpp"
#include "mesh/topology.hpp"
#include "verification/analytic.hpp"
#include "fibers/rule_ellipsoid.hpp"
#include "fibers/rule_ldrb.hpp"
#include "fibers/dti_import.hpp"
#include "fibers/vector_import.hpp"
#include "mesh/cell_geometry.hpp"

namespace poroheart {
namespace {

int mpi_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

// Moves every corner node that is not on a tagged boundary facet by a random vector (uniform in the
// ball of radius amount * h, h the shortest edge at the node; a fixed seed, so runs repeat), then
// puts the interior mid-side nodes of quadratic cells back at the middle of their edge (straight
// edges: a distorted, not a curved, mesh). The boundary stays in place.
void perturb_interior_nodes(Mesh& mesh, double amount, unsigned seed) {
  std::vector<double> h(mesh.X.size(), std::numeric_limits<double>::infinity());
  const int nc = corner_count(mesh.cells.type);
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const auto cell = mesh.cells.cell(c);
    for (int a = 0; a < nc; ++a)
      for (int b = a + 1; b < nc; ++b) {
        const double e = (mesh.X[cell[a]] - mesh.X[cell[b]]).norm();
        for (auto n : cell) h[n] = std::min(h[n], e);
      }
  }
  std::vector<char> on_boundary(mesh.X.size(), 0);
  for (auto n : mesh.facets.nodes) on_boundary[n] = 1;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<char> corner(mesh.X.size(), 0);
  for (std::size_t c = 0; c < mesh.cells.size(); ++c)
    for (int a = 0; a < nc; ++a) corner[mesh.cells.cell(c)[a]] = 1;
  for (std::size_t n = 0; n < mesh.X.size(); ++n) {
    if (on_boundary[n] || !corner[n] || !std::isfinite(h[n])) continue;
    Vec3 d;
    do d = Vec3(u(rng), u(rng), mesh.dim == 3 ? u(rng) : 0.0);
    while (d.norm() > 1.0);
    mesh.X[n] += amount * h[n] * d;
  }
  // Mid-side nodes back onto their edges' midpoints.
  const auto edges = mid_edge_corners(mesh.cells.type);
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const auto cell = mesh.cells.cell(c);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const auto mid = cell[static_cast<std::size_t>(nc) + e];
      if (!on_boundary[mid]) mesh.X[mid] = 0.5 * (mesh.X[cell[edges[e][0]]] + mesh.X[cell[edges[e][1]]]);
    }
  }
}

// mesh: {file: PATH} or {geo: PATH, parameters: {N: 40}, order: 2}, optionally perturb: 0.2
// (interior nodes moved by up to 0.2 h, for the stress tests) and seed: N
Mesh read_scene_mesh(const ConfigNode& node, std::string& mesh_file) {
  std::filesystem::path file;
  const bool has_geo = node.has("geo"), has_file = node.has("file");
  if (has_geo == has_file)
    node.fail(has_geo ? "give either 'file' (a mesh) or 'geo' (a Gmsh script to mesh), not both"
                      : "expected {file: PATH} (a .msh or .vtu mesh) or {geo: PATH, parameters: {...}, order: 1 or 2} "
                        "(a Gmsh script to mesh)");
  if (has_geo) {
    const std::filesystem::path geo = node.existing_file("geo");
    std::map<std::string, double> params;
    std::string suffix;
    if (auto p = node.optional_child("parameters")) {
      for (const auto& k : p->keys()) {
        params[k] = p->child(k).as_number();
        std::ostringstream s;
        s << "_" << k << params[k];
        suffix += s.str();
      }
    }
    const int order = node.integer("order", 1, Range::closed(1, 2));
    file = geo.parent_path() / "generated" / (geo.stem().string() + suffix + "_o" + std::to_string(order) + ".msh");
    // One rank meshes, the others wait and read the same file.
    try {
      collectively([&] {
        if (mpi_rank() == 0) generate_mesh(geo, params, order, file);
      });
    } catch (const InputError& e) {
      node.child("geo").fail(e.what());
    }
  } else {
    file = node.existing_file("file");
  }
  mesh_file = file.string();
  Mesh mesh;
  try {
    mesh = read_mesh(file);
  } catch (const InputError& e) {  // the mesh file's own error, at the key that named it
    node.child(has_geo ? "geo" : "file").fail(e.what());
  }
  if (node.has("perturb")) {  // the stress tests' distorted meshes
    const double amount = node.number("perturb", Range::closed(0.0, 0.5));
    const auto seed = static_cast<unsigned>(node.integer("seed", 1, Range::closed(0, 1e9)));
    perturb_interior_nodes(mesh, amount, seed);
    const BadCells bad = find_bad_cells(mesh);
    if (bad.count > 0)
      node.child("perturb").fail("perturbing the nodes by " + std::to_string(amount) + " h inverts " +
                                 std::to_string(bad.count) + " cells (first: cell " + std::to_string(bad.first) +
                                 "); use a smaller amount");
  }
  return mesh;
}

// scale: linear | analytic | {cosine_ramp: T} | [[t, factor], ...]. `analytic` follows the
// verification solution's boundary factor.
TimeFunction read_scale(const ConfigNode& bc, double t_end, const std::shared_ptr<const AnalyticSolution>& analytic) {
  TimeFunction fn;
  auto node = bc.optional_child("scale");
  if (!node) return fn;
  if (node->is_scalar()) {
    const std::string kind = node->as_choice({"linear", "analytic"});
    if (kind == "linear") {
      fn.table = {{0.0, 0.0}, {t_end, 1.0}};
      return fn;
    }
    if (!analytic) node->fail("'analytic' needs a verification block naming an analytic solution");
    fn.exact = [analytic](double t) { return analytic->boundary_factor(t); };
    return fn;
  }
  if (node->is_map()) {  // {cosine_ramp: T}: 0.5 (1 - cos(pi t / T)) up to T, then 1 (the seed's inflow)
    const double T = node->number("cosine_ramp", Range::positive());
    fn.exact = [T](double t) { return t <= 0.0 ? 0.0 : (t < T ? 0.5 * (1.0 - std::cos(M_PI * t / T)) : 1.0); };
    return fn;
  }
  double last_t = -1e300;
  for (const auto& row : node->items()) {
    const auto v = row.as_numbers(2);
    if (v[0] <= last_t) row.fail("times in a scale table must increase");
    last_t = v[0];
    fn.table.emplace_back(v[0], v[1]);
  }
  if (fn.table.empty()) node->fail("expected 'linear' or a list of [t, factor] pairs");
  return fn;
}

// fibers: the fiber field of the whole mesh, from a rule or a file:
//   {rule: ellipsoid, rs_endo: 7, rs_epi: 10, rl_endo: 17, rl_epi: 20, alpha_endo: 90, alpha_epi: -90}
//   {rule: ldrb, endo: [endo], epi: epi, base: base, alpha_endo: 60, alpha_epi: -60, beta_endo: 0, beta_epi: 0}
}  // namespace

FiberFrame read_frame(const ConfigNode& node) {
  FiberFrame fr;
  const auto fv = node.child("f").as_numbers(3);
  Vec3 f(fv[0], fv[1], fv[2]);
  if (f.norm() < 1e-12) node.child("f").fail("the fiber direction must not be zero");
  f.normalize();
  Vec3 s = f.unitOrthogonal();
  if (node.has("s")) {
    const auto sv = node.child("s").as_numbers(3);
    s = Vec3(sv[0], sv[1], sv[2]);
    s -= s.dot(f) * f;  // Gram–Schmidt: the sheet is made orthogonal to the fiber
    if (s.norm() < 1e-12) node.child("s").fail("the sheet direction must not be parallel to the fiber");
    s.normalize();
  }
  fr.f = f;
  fr.s = s;
  fr.n = f.cross(s);
  return fr;
}

std::shared_ptr<const FiberField> build_fiber_field(const ConfigNode& node, const Mesh& mesh) {
  auto field = std::make_shared<FiberField>();
  const int sources = node.has("rule") + node.has("file") + node.has("lon") + node.has("dti");
  if (sources != 1)
    node.fail("expected exactly one fiber source: rule (ellipsoid | ldrb), file (a .vtu with fiber/sheet "
              "arrays), lon (an openCARP .lon file) or dti (a NIfTI tensor or eigenvector image)");
  // The import's own errors (inside the file) are reported at this config node; the config's
  // (a missing file, a bad option) name their key already.
  auto import = [&](auto&& read) {
    try {
      *field = read();
    } catch (const InputError& e) {
      node.fail(e.what());
    }
    return field;
  };
  if (node.has("file")) {
    const auto file = node.existing_file("file");
    const std::string fiber = node.string("fiber_array", "fiber"), sheet = node.string("sheet_array", "sheet");
    return import([&] { return fibers_from_vtu(mesh, file, fiber, sheet); });
  }
  if (node.has("lon")) {
    const auto file = node.existing_file("lon");
    return import([&] { return fibers_from_lon(mesh, file); });
  }
  if (node.has("dti")) {
    DtiOptions o;
    o.image = node.existing_file("dti");
    o.kind = node.choice("kind", std::string("tensor"), {"tensor", "vector"}) == "tensor" ? DtiOptions::Tensor
                                                                                        : DtiOptions::Vector;
    if (node.has("fa")) o.fa = node.existing_file("fa");
    o.fa_min = node.number("fa_min", 0.0, Range::closed(0.0, 1.0));
    o.interpolation = node.choice("interpolation", std::string("log_euclidean"), {"log_euclidean", "nearest"}) ==
                              "nearest"
                          ? DtiOptions::Nearest
                          : DtiOptions::LogEuclidean;
    o.components = node.choice("components", std::string("world"), {"world", "voxel"}) == "voxel"
                       ? DtiOptions::VoxelAxes
                       : DtiOptions::WorldAxes;
    if (node.has("transform")) {  // image world (mm) -> mesh (mm), 4x4 row-major
      const auto t = node.child("transform").as_numbers(16);
      for (int i = 0; i < 16; ++i) o.transform(i / 4, i % 4) = t[static_cast<std::size_t>(i)];
    }
    return import([&] { return fibers_from_dti(mesh, o); });
  }
  const std::string rule = node.child("rule").as_choice({"ellipsoid", "ldrb"});
  if (rule == "ellipsoid") {
    EllipsoidRule r;
    r.rs_endo = node.number("rs_endo", r.rs_endo, Range::positive());
    r.rs_epi = node.number("rs_epi", r.rs_epi, Range::positive());
    r.rl_endo = node.number("rl_endo", r.rl_endo, Range::positive());
    r.rl_epi = node.number("rl_epi", r.rl_epi, Range::positive());
    r.alpha_endo = node.number("alpha_endo", r.alpha_endo, Range::closed(-180, 180));
    r.alpha_epi = node.number("alpha_epi", r.alpha_epi, Range::closed(-180, 180));
    if (r.rs_epi <= r.rs_endo || r.rl_epi <= r.rl_endo) node.fail("the epicardial radii must exceed the endocardial ones");
    field->location = FiberField::Location::Rule;
    field->rule = [r](const Vec3& X) { return ellipsoid_frame(r, X); };
    field->source = "rule ellipsoid (Land et al. 2015, Problem 3)";
    return field;
  }
  LdrbRule r;
  const ConfigNode endo = node.child("endo");
  if (endo.is_scalar()) r.endo = {endo.as_string()};
  else
    for (const auto& e : endo.items()) r.endo.push_back(e.as_string());
  r.epi = node.string("epi");
  r.base = node.string("base");
  r.alpha_endo = node.number("alpha_endo", r.alpha_endo, Range::closed(-180, 180));
  r.alpha_epi = node.number("alpha_epi", r.alpha_epi, Range::closed(-180, 180));
  r.beta_endo = node.number("beta_endo", r.beta_endo, Range::closed(-180, 180));
  r.beta_epi = node.number("beta_epi", r.beta_epi, Range::closed(-180, 180));
  try {
    for (const auto& name : r.endo) surface_tag(mesh, name);
    surface_tag(mesh, r.epi);
    surface_tag(mesh, r.base);
  } catch (const InputError& e) {
    node.fail(e.what());
  }
  *field = ldrb_fibers(mesh, r);
  return field;
}

namespace {

std::array<bool, 3> read_components(const ConfigNode& bc, int dim) {
  std::array<bool, 3> c{true, true, dim == 3};
  auto node = bc.optional_child("components");
  if (!node) return c;
  c = {false, false, false};
  const std::vector<std::string> names = dim == 3 ? std::vector<std::string>{"x", "y", "z"}
                                                  : std::vector<std::string>{"x", "y"};
  for (const auto& item : node->items()) {
    const std::string s = item.as_choice(names);
    c[s[0] - 'x'] = true;
  }
  return c;
}

Vec3 read_vector(const ConfigNode& node, int dim) {
  const auto v = node.as_numbers(static_cast<std::size_t>(dim));
  return Vec3(v[0], v[1], dim == 3 ? v[2] : 0.0);
}

}  // namespace

namespace {

// A wall-clock duration key (core/duration.hpp), in seconds.
double duration_seconds(const ConfigNode& node) {
  const auto seconds = parse_duration(node.as_string());
  if (!seconds) node.fail("expected " + std::string(kDurationForms) + ", not '" + node.as_string() + "'");
  return *seconds;
}

}  // namespace

std::vector<std::string> stage_names(const Scene& scene) {
  std::vector<std::string> stages;
  bool activation = false, ode = false;
  for (const auto& m : scene.materials)
    if (m.activation) {
      activation = true;
      ode = ode || !m.activation->states().empty();
    }
  if (activation) stages.emplace_back(ode ? "activation_ode" : "activation_prescribed");
  if (scene.electrophysiology)
    stages.emplace_back(scene.electrophysiology->tension_model ? "cell_ode+tension+monodomain_diffusion"
                                                               : "cell_ode+monodomain_diffusion");
  if (scene.mechanics) {
    const std::string solid = scene.solid.inertia ? "solid_dynamic_theta" : "solid_quasi_static";
    stages.push_back(scene.solid.perfusion ? solid + "+darcy_theta" : solid);
  }
  stages.emplace_back("output");
  return stages;
}

Scene build_scene(const Config& config, const Registries& registries) {
  Scene sc;
  const ConfigNode root = config.root();
  sc.config_file = config.file();
  sc.name = root.string("name", std::filesystem::path(config.file()).stem().string());

  sc.mesh = read_scene_mesh(root.child("mesh"), sc.mesh_file);
  Mesh& mesh = sc.mesh;

  // Time first: ramps refer to t_end.
  const ConfigNode time = root.child("time");
  sc.time.t_end = time.number("t_end", Range::positive());
  sc.time.dt = time.number("dt", Range::positive());
  sc.time.dt_initial = time.number("dt_initial", sc.time.dt, Range::positive());
  if (sc.time.dt_initial > sc.time.dt) time.child("dt_initial").fail("dt_initial must not exceed dt");
  sc.time.dt_min = time.number("dt_min", std::min(sc.time.dt * 1e-4, sc.time.dt_initial), Range::positive());
  sc.time.cut_factor = time.number("cut_factor", 0.5, {0.0, 1.0, true, true});
  sc.time.growth = time.number("growth", 1.5, Range::closed(1.0, 10.0));
  sc.time.theta = time.number("theta", 1.0, {0.0, 1.0, true, false});
  if (sc.time.dt > sc.time.t_end) time.child("dt").fail("dt is larger than t_end");
  sc.time.cell.method =
      cell_method_from_name(time.choice("cell_integrator", std::string("backward_euler"), cell_method_names()));
  sc.time.cell.substeps = time.integer("cell_substeps", 1, Range::closed(1, 100000));
  sc.time.cell.rtol = time.number("cell_rtol", 1e-6, Range::positive());
  sc.time.cell.atol = time.number("cell_atol", 1e-8, Range::positive());

  // Solid formulation.
  const auto solid = root.optional_child("solid");
  const std::string formulation =
      solid ? solid->choice("formulation", "displacement", {"displacement", "mixed"}) : "displacement";
  sc.solid.mixed = formulation == "mixed";
  if (sc.solid.mixed && mesh.cells.type != CellType::Tet10)
    solid->child("formulation")
        .fail("the mixed (Taylor-Hood) formulation needs Tet10 cells (quadratic displacement, linear pressure); "
              "the mesh " + sc.mesh_file + " has " + std::string(cell_name(mesh.cells.type)) + " cells");
  sc.solid.inertia =
      solid && solid->choice("dynamics", "quasi_static", {"quasi_static", "inertia"}) == "inertia";

  // Analytic solution to compare with (verification scenes).
  std::shared_ptr<const AnalyticSolution> analytic;
  if (auto v = root.optional_child("verification")) {
    VerificationSpec spec;
    spec.solution = v->choice("solution", std::string("terzaghi"), {"terzaghi", "mandel"});
    for (const auto& key : analytic_parameters(spec.solution))
      if (v->has(key)) spec.parameters[key] = v->number(key);
    try {
      analytic = make_analytic_solution(spec);
    } catch (const InputError& e) {
      v->fail(e.what());
    }
    sc.verification = spec;
  }

  // Materials by region. A scene without materials is electrophysiology only (no mechanics).
  sc.mechanics = root.has("materials") || !root.has("electrophysiology");
  if (!sc.mechanics)
    for (const char* key : {"solid", "perfusion", "boundary_conditions", "verification"})
      if (root.has(key))
        root.child(key).fail(std::string("'") + key +
                             "' needs a materials block (without one the scene is electrophysiology only)");
  std::set<int> covered;
  for (const auto& m : sc.mechanics ? root.child("materials").items() : std::vector<ConfigNode>{}) {
    // `region: NAME`, or `region: [NAME, ...]` for one material over several regions (each keeps
    // its own activation state).
    const ConfigNode region = m.child("region");
    const std::vector<std::string> regions = region.is_sequence() ? region.as_strings()
                                                                  : std::vector<std::string>{region.as_string()};
    if (regions.empty()) region.fail("expected a region name or a list of region names");
    Material mat;
    mat.density = m.number("density", 0.0, Range::non_negative());
    if (auto f = m.optional_child("fibers")) mat.frame = read_frame(*f);
    if (auto a = m.optional_child("activation")) {
      mat.activation = registries.activation.create(*a);
      mat.activation_name = a->string("type");
    }
    for (const auto& part : m.child("tissue").items()) {
      mat.parts.push_back(registries.tissue.create(part));
      mat.part_names.push_back(part.string("type"));
    }
    if (mat.parts.empty()) m.child("tissue").fail("expected at least one tissue model");
    for (const auto& name : regions) {
      mat.region = name;
      try {
        mat.tag = region_tag(mesh, name);
      } catch (const InputError& e) {
        region.fail(e.what());
      }
      if (!covered.insert(mat.tag).second) region.fail("region '" + name + "' has two materials");
      sc.materials.push_back(mat);
    }
  }
  for (const auto& [name, tag] : mesh.region_names)
    if (sc.mechanics && !covered.count(tag) && std::count(mesh.cells.tags.begin(), mesh.cells.tags.end(), tag))
      root.child("materials").fail("region '" + name + "' of the mesh has no material");

  if (auto f = root.optional_child("fibers")) {
    for (const auto& m : sc.mechanics ? root.child("materials").items() : std::vector<ConfigNode>{})
      if (m.has("fibers"))
        m.child("fibers").fail("the scene has a fibers block for the whole mesh; remove the region's own fibers");
    sc.solid.fibers = build_fiber_field(*f, mesh);
  }
  if (auto e = root.optional_child("electrophysiology")) {
    sc.electrophysiology = read_electrophysiology(*e, mesh, registries, sc.solid.fibers);
    sc.electrophysiology->integrator = sc.time.cell;
    if (sc.electrophysiology->dt > sc.time.dt) e->child("dt").fail("the electrophysiology step must not exceed time.dt");
  }

  if (sc.solid.inertia &&
      std::none_of(sc.materials.begin(), sc.materials.end(), [](const Material& m) { return m.density > 0.0; }))
    solid->child("dynamics").fail("inertia needs a material with density > 0 (materials[i].density, kg/mm^3)");

  // Perfusion (Darcy flow in the tissue): a pore-pressure field on the corner nodes, P1-P1
  // (stabilised) on linear cells, Taylor–Hood on quadratic ones.
  if (auto pf = root.optional_child("perfusion")) {
    if (sc.solid.mixed)
      solid->child("formulation")
          .fail("perfusion brings its own pressure field (the pore pressure); use formulation: displacement");
    auto perf = std::make_shared<Perfusion>();
    perf->porosity = registries.porosity.create(pf->child("porosity"));
    perf->permeability = registries.permeability.create(pf->child("permeability"));
    if (auto fl = pf->optional_child("fluid")) {
      perf->viscosity = fl->number("viscosity", perf->viscosity, Range::positive());
      perf->density = fl->number("density", perf->density, Range::positive());
    }
    const bool equal_order = nodes_per_cell(mesh.cells.type) == corner_count(mesh.cells.type);
    const std::string stab =
        pf->choice("stabilization", std::string(equal_order ? "pressure_laplacian" : "none"), {"pressure_laplacian", "none"});
    if (stab == "pressure_laplacian") {
      // M: the largest normal stiffness of the tissue at rest (lambda + 2 mu for isotropic laws).
      double M = 0.0;
      TissuePoint rest;
      TissueResponse r;
      for (const auto& m : sc.materials) {
        m.evaluate(rest, false, r);
        for (int i = 0; i < mesh.dim; ++i) M = std::max(M, r.dS_dE(i, i));
      }
      M = pf->number("stabilization_modulus", M, Range::positive());
      perf->stabilization_modulus = M;
    }
    sc.solid.perfusion = perf;
  }

  // Quadrature: exact for the mass matrix of the cell's own shape functions (quadratic cells,
  // tensor-product cells, and the fluid content of P1-P1 simplices), one point for the constant
  // strain of linear simplices.
  int default_degree = 1;
  switch (mesh.cells.type) {
    case CellType::Tet10: case CellType::Tri6: default_degree = 4; break;
    case CellType::Hex8: case CellType::Quad4: default_degree = 3; break;
    default: default_degree = sc.solid.perfusion ? 2 : 1;
  }
  sc.solid.quadrature_degree = solid ? solid->integer("quadrature_degree", default_degree, Range::closed(1, 8))
                                     : default_degree;
  sc.solid.facet_quadrature_degree = sc.solid.quadrature_degree;

  build_topology(mesh);
  // Boundary conditions on named surfaces.
  if (auto bcs = root.optional_child("boundary_conditions")) {
    for (const auto& b : bcs->items()) {
      BoundaryCondition bc;
      bc.surface = b.string("surface");
      try {
        bc.tag = surface_tag(mesh, bc.surface);
      } catch (const InputError& e) {
        b.child("surface").fail(e.what());
      }
      const std::string type = b.child("type").as_choice(
          {"dirichlet", "pressure", "traction", "spring", "fluid_pressure", "fluid_inflow", "impervious"});
      const bool fluid = type == "fluid_pressure" || type == "fluid_inflow" || type == "impervious";
      if (fluid && !sc.solid.perfusion)
        b.child("type").fail("'" + type + "' is a fluid condition, but the scene has no perfusion block");
      if (type == "impervious") {  // no flux: the natural condition, nothing to assemble
        b.optional_child("scale");
        continue;
      }
      if (type == "fluid_pressure" || type == "fluid_inflow") {
        bc.kind = type == "fluid_pressure" ? BcKind::FluidPressure : BcKind::FluidInflow;
        bc.magnitude = b.number("value");
      } else if (type == "dirichlet") {
        bc.kind = BcKind::Dirichlet;
        bc.components = read_components(b, mesh.dim);
        if (auto v = b.optional_child("value")) bc.value = read_vector(*v, mesh.dim);
      } else if (type == "pressure") {
        bc.kind = BcKind::Pressure;
        bc.magnitude = b.number("value");
      } else if (type == "traction") {
        bc.kind = BcKind::Traction;
        bc.value = read_vector(b.child("value"), mesh.dim);
      } else {
        bc.kind = BcKind::Spring;
        bc.magnitude = b.number("stiffness", Range::non_negative());
        bc.normal_only = b.choice("direction", "all", {"all", "normal"}) == "normal";
      }
      bc.scale = read_scale(b, sc.time.t_end, analytic);
      sc.bcs.push_back(std::move(bc));
    }
  }

  // Solver.
  if (auto s = root.optional_child("solver")) {
    if (auto n = s->optional_child("newton")) {
      sc.newton.rtol = n->number("rtol", sc.newton.rtol, Range::positive());
      sc.newton.atol = n->number("atol", sc.newton.atol, Range::positive());
      sc.newton.stol = n->number("stol", sc.newton.stol, Range::non_negative());
      sc.newton.max_iterations = n->integer("max_iterations", sc.newton.max_iterations, Range::closed(1, 1000));
      sc.newton.line_search = n->choice("line_search", sc.newton.line_search, {"bt", "basic", "l2", "cp"});
      sc.newton.jacobian_reuse = n->number("jacobian_reuse", 0.0, {0.0, 1.0, false, true});
    }
    if (auto l = s->optional_child("linear")) {
      sc.linear.type = l->choice("type", sc.linear.type, {"direct", "gamg", "hypre", "fieldsplit"});
      sc.linear.rtol = l->number("rtol", sc.linear.rtol, {0.0, 1.0, true, true});
      sc.linear.petsc_options = l->string("petsc_options", "");
      if (sc.linear.type == "fieldsplit" && !sc.solid.has_pressure())
        l->child("type").fail("fieldsplit needs a pressure field to split off (the mixed formulation or perfusion)");
      if (sc.linear.type == "gamg" && sc.solid.has_pressure())
        l->child("type").fail("gamg is for displacement-only systems; use fieldsplit or direct with a pressure field");
    }
    sc.solid.min_jacobian = s->number("min_jacobian", sc.solid.min_jacobian, {0.0, 1.0, false, true});
  }

  // Output.
  const auto out = root.optional_child("output");
  sc.output.directory = out ? std::filesystem::path(out->string("directory", "out/" + sc.name))
                            : std::filesystem::path("out/" + sc.name);
  sc.output.every = out ? out->integer("every", 1, Range::closed(1, 1e9)) : 1;
  sc.output.vtu = out ? out->flag("vtu", true) : true;
  if (out && out->has("compression")) {
    const std::string c = out->child("compression").as_choice({"zlib", "lz4", "none"});
    sc.output.compression = c == "lz4" ? io::Compression::LZ4 : c == "none" ? io::Compression::None : io::Compression::ZLib;
  }
  const std::vector<std::string> all_fields = {
      "displacement", "pressure",  "J",          "cauchy_stress",   "fibers",        "region",
      "porosity",     "fluid_content", "darcy_flux", "potential", "activation_time", "active_tension"};
  const std::set<std::string> mechanics_fields = {"displacement", "J", "cauchy_stress", "fibers"};
  const std::set<std::string> ep_fields = {"potential", "activation_time"};
  const std::set<std::string> perfusion_fields = {"porosity", "fluid_content", "darcy_flux"};
  // The active tension: the electrophysiology's tension model (per node) or, without one, the
  // materials' activation models (per cell).
  const bool has_tension = sc.electrophysiology ? sc.electrophysiology->tension_model != nullptr
                                                : std::any_of(sc.materials.begin(), sc.materials.end(),
                                                              [](const Material& m) { return m.activation != nullptr; });
  if (out && out->has("fields")) {
    for (const auto& f : out->child("fields").items()) {
      const std::string name = f.as_choice(all_fields);
      if (perfusion_fields.count(name) && !sc.solid.perfusion) f.fail("'" + name + "' needs a perfusion block");
      if (name == "pressure" && !sc.solid.has_pressure())
        f.fail("this scene has no pressure field (no perfusion block, formulation is not 'mixed')");
      if (mechanics_fields.count(name) && !sc.mechanics) f.fail("'" + name + "' needs mechanics (a materials block)");
      if (ep_fields.count(name) && !sc.electrophysiology) f.fail("'" + name + "' needs an electrophysiology block");
      if (name == "active_tension" && !has_tension)
        f.fail(sc.electrophysiology ? "'active_tension' needs a tension_model in the electrophysiology block"
                                    : "'active_tension' needs a material with an activation model");
      sc.output.fields.insert(name);
    }
  } else {
    sc.output.fields = {all_fields.begin(), all_fields.end()};
    if (!sc.solid.perfusion)
      for (const auto& f : perfusion_fields) sc.output.fields.erase(f);
    if (!sc.solid.has_pressure()) sc.output.fields.erase("pressure");
    if (!sc.mechanics)
      for (const auto& f : mechanics_fields) sc.output.fields.erase(f);
    if (!sc.electrophysiology)
      for (const auto& f : ep_fields) sc.output.fields.erase(f);
    if (!has_tension) sc.output.fields.erase("active_tension");
  }

  // Probes.
  if (auto probes = root.optional_child("probes")) {
    std::set<std::string> names;
    for (const auto& p : probes->items()) {
      ProbeSpec spec;
      spec.name = p.string("name");
      if (!names.insert(spec.name).second) p.child("name").fail("two probes named '" + spec.name + "'");
      const std::string type = p.child("type").as_choice({"position", "displacement", "pressure", "reaction_force",
                                                          "cavity_volume", "fluid_mass", "fluid_outflow",
                                                          "active_tension", "pressure_max", "pressure_min",
                                                          "activation_time", "potential", "strain_energy",
                                                          "kinetic_energy"});
      const bool ep_probe = type == "activation_time" || type == "potential";
      if (ep_probe && !sc.electrophysiology) p.child("type").fail("'" + type + "' needs an electrophysiology block");
      if (!ep_probe && !sc.mechanics) p.child("type").fail("'" + type + "' needs mechanics (a materials block)");
      if ((type == "pressure_max" || type == "pressure_min") && !sc.solid.has_pressure())
        p.child("type").fail("'" + type + "' needs a pressure field (a perfusion block or the mixed formulation)");
      if ((type == "fluid_mass" || type == "fluid_outflow") && !sc.solid.perfusion)
        p.child("type").fail("'" + type + "' needs a perfusion block");
      if (type == "kinetic_energy" && !sc.solid.inertia)
        p.child("type").fail("'kinetic_energy' needs solid.dynamics: inertia");
      if (type == "position" || type == "displacement" || type == "pressure" || ep_probe) {
        spec.kind = type == "position" ? ProbeKind::Position
                    : type == "displacement" ? ProbeKind::Displacement
                    : type == "pressure" ? ProbeKind::Pressure
                    : type == "activation_time" ? ProbeKind::ActivationTime
                                                 : ProbeKind::Potential;
        spec.point = read_vector(p.child("point"), mesh.dim);
        std::size_t cell = 0;
        Eigen::VectorXd N;
        if (!locate_point(mesh, spec.point, cell, N)) {
          std::ostringstream s;
          s << "probe '" << spec.name << "': the point (" << spec.point.x() << ", " << spec.point.y() << ", "
            << spec.point.z() << ") is not inside the mesh " << sc.mesh_file;
          p.child("point").fail(s.str());
        }
        if (spec.kind == ProbeKind::Pressure && !sc.solid.has_pressure())
          p.child("type").fail("this scene has no pressure field (no perfusion block, formulation is not 'mixed')");
      } else if (type == "fluid_mass") {
        spec.kind = ProbeKind::FluidMass;
      } else if (type == "strain_energy" || type == "kinetic_energy") {  // of the whole body (uJ)
        spec.kind = type == "strain_energy" ? ProbeKind::StrainEnergy : ProbeKind::KineticEnergy;
      } else if (type == "pressure_max" || type == "pressure_min") {  // over the pressure nodes (of a region)
        spec.kind = type == "pressure_max" ? ProbeKind::PressureMax : ProbeKind::PressureMin;
        if (auto r = p.optional_child("region")) {
          try {
            spec.region = region_tag(mesh, r->as_string());
          } catch (const InputError& e) {
            r->fail(e.what());
          }
        }
      } else if (type == "active_tension") {  // the tension of a region's activation model
        spec.kind = ProbeKind::ActiveTension;
        const std::string region = p.string("region");
        const auto it = std::find_if(sc.materials.begin(), sc.materials.end(),
                                     [&](const Material& m) { return m.region == region; });
        if (it == sc.materials.end()) p.child("region").fail("no material for region '" + region + "'");
        if (!it->activation) p.child("region").fail("region '" + region + "' has no activation model");
        spec.tag = it->tag;
      } else {
        spec.kind = type == "reaction_force" ? ProbeKind::ReactionForce
                                             : (type == "cavity_volume" ? ProbeKind::CavityVolume : ProbeKind::FluidOutflow);
        spec.surface = p.string("surface");
        try {
          spec.tag = surface_tag(mesh, spec.surface);
        } catch (const InputError& e) {
          p.child("surface").fail(e.what());
        }
      }
      sc.probes.push_back(spec);
    }
  }
  if (auto c = root.optional_child("checkpoint")) {
    if (c->has("every")) sc.checkpoint_every = c->child("every").as_int(Range::closed(1, 1e9));
    if (c->has("max_wall_time")) sc.max_wall_time_s = duration_seconds(c->child("max_wall_time"));
    if (c->has("stop_grace")) sc.newton.stop_grace = duration_seconds(c->child("stop_grace"));
  }
  config.reject_unknown_keys();
  return sc;
}

}  // namespace poroheart
