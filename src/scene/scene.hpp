#pragma once
// A scene: everything a run needs, built from the config by build_scene() — the only place
// that turns names into objects. What the config does not name is not built.
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/registries.hpp"
#include "io/vtu_writer.hpp"
#include "mesh/mesh.hpp"
#include "physics/monodomain.hpp"
#include "physics/solid_problem.hpp"
#include "solve/newton.hpp"
#include "time/cell_integrators.hpp"

namespace poroheart {

struct TimeOptions {
  double t_end = 1.0;
  double dt = 1.0;          // the largest step
  double dt_initial = 1.0;  // the first step; later ones grow by `growth` after easy steps, up to dt
  double theta = 1.0;       // one-step-theta: 1 backward Euler, 0.5 trapezoidal (inertia only)
  double dt_min = 1e-6;     // smallest step after cuts (s)
  double cut_factor = 0.5;  // dt multiplier after a failed step
  double growth = 1.5;      // dt multiplier after an easy step, up to dt
  int easy_iterations = 4;  // a step that took at most this many Newton iterations is easy
  CellIntegratorOptions cell;  // activation ODEs: method, substeps per time step, tolerances
};

struct OutputOptions {
  std::filesystem::path directory;
  int every = 1;                 // output every N accepted steps (the last step always)
  std::set<std::string> fields;  // of: displacement, pressure, J, cauchy_stress, fibers, region,
                                 // porosity, fluid_content, darcy_flux (perfusion)
  bool vtu = true;
  io::Compression compression = io::Compression::ZLib;
};

enum class ProbeKind {
  Position, Displacement, Pressure, ReactionForce, CavityVolume, FluidMass, FluidOutflow, ActiveTension,
  PressureMax, PressureMin, ActivationTime, Potential, StrainEnergy, KineticEnergy
};

struct ProbeSpec {
  std::string name;
  ProbeKind kind = ProbeKind::Position;
  Vec3 point = Vec3::Zero();
  std::string surface;
  int tag = 0;
  std::optional<int> region;  // pressure_max / pressure_min over this region's cells (else all)
};

// An analytic solution the run is compared with (summary.json "errors"): its name and the
// parameters that define it, stated independently of the scene's own model blocks.
struct VerificationSpec {
  std::string solution;                 // terzaghi | mandel
  std::map<std::string, double> parameters;
};

struct Scene {
  std::string name;
  std::filesystem::path config_file;
  Mesh mesh;
  std::string mesh_file;
  bool mechanics = true;                  // false: electrophysiology only (no materials block)
  std::vector<Material> materials;
  std::vector<BoundaryCondition> bcs;
  SolidOptions solid;
  NewtonOptions newton;
  LinearSolverOptions linear;
  TimeOptions time;
  OutputOptions output;
  std::vector<ProbeSpec> probes;
  std::optional<VerificationSpec> verification;
  std::optional<ElectrophysiologyOptions> electrophysiology;  // monodomain EP, if the config has it
  int checkpoint_every = 0;  // write a checkpoint every N accepted steps (0: never)
  // Stop with a checkpoint before the next step would pass this wall time (s; run --max-wall-time).
  std::optional<double> max_wall_time_s;
};

// The stages a run of this scene advances each step, in their order: the regions' activation
// (activation_ode, or activation_prescribed when no model has ODE states), the cells and the
// monodomain (cell_ode or cell_ode+tension, monodomain_diffusion), the solid
// (solid_quasi_static or solid_dynamic_theta) and Darcy flow (darcy_theta). summary.json and
// `poroheart check` list these.
std::vector<std::string> stage_names(const Scene& scene);

// A uniform frame {f: [x, y, z], s: [x, y, z]} (s optional, made orthogonal to f).
FiberFrame read_frame(const ConfigNode& node);

// The fiber field a `fibers` block describes (rule or file) on `mesh`; InputError on bad input.
std::shared_ptr<const FiberField> build_fiber_field(const ConfigNode& node, const Mesh& mesh);

// The `electrophysiology` block (monodomain, cell and tension models, conductivities, stimuli);
// `fibers` is the scene's fiber field, if any. InputError on bad input.
ElectrophysiologyOptions read_electrophysiology(const ConfigNode& node, const Mesh& mesh, const Registries& registries,
                                                std::shared_ptr<const FiberField> fibers);

// Reads the config (and the mesh it names) into a Scene; InputError on anything wrong.
// Unknown keys are rejected once the whole scene has been read.
Scene build_scene(const Config& config, const Registries& registries);

}  // namespace poroheart
