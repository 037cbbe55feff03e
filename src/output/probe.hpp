#pragma once
// A probe: one quantity recorded at every accepted step (a column of probes.csv, a value of
// summary.json "probes"), chosen by `type` in the scene's `probes` block. Each type is one file
// in output/probes/ and one line in output/probes/register.cpp (Registry<Probe>, family "probe").
#include <Eigen/Dense>

#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/registry.hpp"
#include "physics/material.hpp"
#include "physics/monodomain.hpp"
#include "physics/solid_problem.hpp"
#include "time/activation_stage.hpp"
#include "time/mechanics_stage.hpp"

namespace poroheart {

// What a probe's block is checked against when the scene is read.
struct ProbeScene {
  MPI_Comm comm;  // the ranks the mesh is split over
  const Mesh& mesh;
  std::string mesh_file;
  bool mechanics = false;
  bool electrophysiology = false;
  bool pressure_field = false;  // mixed formulation or perfusion
  bool perfusion = false;
  bool inertia = false;
  const std::vector<Material>& materials;
  const CirculationModel* circulation = nullptr;  // the scene's 0D circulation, if any
  bool contact = false;                           // a contact interface
};

// What a probe reads at an accepted step, on every rank: this rank's part of the mesh and of the
// fields; the solid parts are null without mechanics.
struct ProbeInputs {
  MPI_Comm comm;
  const Mesh& mesh;
  SolidProblem* problem = nullptr;
  const MechanicsStage* mechanics = nullptr;
  const ActivationStage* activation = nullptr;
  Monodomain* ep = nullptr;
  double t = 0.0, dt = 0.0;                         // the step (dt = 0 at the initial state)
  const SolidProblem::LocalValues* u = nullptr;     // the solid solution at this rank's nodes
  const double* r = nullptr;                        // the raw residual f_int - f_ext in the owned rows (needs_reactions)

  double residual(PetscInt owned_dof) const { return r[owned_dof - problem->dofs().first_owned]; }
  bool owns(std::int64_t node) const { return problem->dofs().node_owner[node] == problem->dofs().rank; }
  // Over all ranks (collective).
  double sum(double local) const;
  Vec3 sum(const Vec3& local) const;
  double max(double local) const;
  double min(double local) const;
};

class Probe {
 public:
  virtual ~Probe() = default;
  // The probe's name and type (set when read), for columns and messages.
  void identify(std::string name, std::string type) {
    name_ = std::move(name);
    type_ = std::move(type);
  }
  const std::string& name() const { return name_; }
  const std::string& type() const { return type_; }

  // Checks the probe's block against the scene and sets it up (its point located, its surface's
  // nodes found); InputError at the offending key.
  virtual void setup(const ConfigNode& block, const ProbeScene& scene) = 0;
  // Before the first step, on every rank.
  virtual void bind(const ProbeInputs&) {}
  virtual int width(int /*dim*/) const { return 1; }  // components (a vector: the mesh's dimension)
  virtual bool needs_reactions() const { return false; }
  // The probe's values (width() of them). Collective: every rank calls it with its part of the
  // fields; the values are the same on every rank.
  virtual std::vector<double> evaluate(const ProbeInputs& in) const = 0;

 protected:
  // InputError at the block's `type` unless the scene has what the probe needs.
  void require(bool has, const ConfigNode& block, const std::string& what) const {
    if (!has) block.child("type").fail("'" + type_ + "' needs " + what);
  }

 private:
  std::string name_, type_;
};

// A reference point of the block's `point` key, located in the mesh (collective); InputError at
// `point` if it is outside.
struct ProbePoint {
  Vec3 X = Vec3::Zero();
  bool here = false;    // this rank assembles the cell that holds it
  std::size_t cell = 0; // that cell (here only)
  Eigen::VectorXd N;    // the cell's shape functions at X (here only)
};
ProbePoint read_probe_point(const ConfigNode& block, const ProbeScene& scene, const std::string& probe);
// The tag of the block's `surface` key; InputError at `surface` if the mesh has no such surface.
int read_probe_surface(const ConfigNode& block, const Mesh& mesh);

// The built-in probe types (output/probes/register.cpp).
void register_probes(Registry<Probe>& r);

}  // namespace poroheart
