#pragma once
// Probes: quantities recorded at every accepted step (probes.csv) and reported at the end
// (summary.json): field values at reference points, reaction forces, cavity volumes.
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"
#include "physics/solid_problem.hpp"

namespace poroheart {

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

class Probes {
 public:
  // Locates every point probe in the reference mesh; InputError if a point is outside.
  Probes(const Mesh& mesh, const SolidProblem& problem, std::vector<ProbeSpec> specs);

  bool needs_reactions() const;
  // Values of all probes, flattened in column order, for the full solution vector U and the
  // full raw residual R (f_int - f_ext; only read when needs_reactions()). `collective` holds,
  // per probe, what all ranks computed together: the fluid mass, the prescribed inflow of a
  // fluid_outflow surface, the active tension, the potential or activation time of a point; dt is the last step (the raw fluid residual is a volume per step).
  std::vector<double> evaluate(const std::vector<double>& U, const std::vector<double>& R,
                               const std::vector<double>& collective, double dt) const;
  std::vector<std::string> columns() const;  // "tip.x", "tip.y", ..., "cavity"
  const std::vector<ProbeSpec>& specs() const { return specs_; }
  int width(std::size_t probe) const;        // components of probe i

 private:
  const Mesh& mesh_;
  const SolidProblem& problem_;
  std::vector<ProbeSpec> specs_;
  struct Located { std::size_t cell; Eigen::VectorXd N; };
  std::vector<Located> located_;                            // per point probe
  std::vector<std::vector<std::int64_t>> surface_nodes_;    // per reaction probe
  std::vector<std::vector<std::int64_t>> ring_nodes_;       // per cavity probe: the open rim
  std::vector<std::vector<std::int64_t>> region_nodes_;     // per pressure extremum over a region
  Vec3 point_value(std::size_t probe, const std::vector<double>& U, bool position) const;
  double pressure_value(std::size_t probe, const std::vector<double>& U) const;
  double cavity_volume(std::size_t probe, const std::vector<double>& U) const;
};

// probes.csv, written by rank 0: one row per accepted step, flushed as it goes.
class ProbeCsv {
 public:
  ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& columns);
  // A restart: keeps the rows of an existing file up to time `resume_at` and appends after them
  // (a new file with the header if there is none).
  ProbeCsv(const std::filesystem::path& file, const std::vector<std::string>& columns, double resume_at);
  // Appends one row, written and flushed as one piece; InputError naming the file if it cannot be
  // written (disk full).
  void add(double t, const std::vector<double>& values);

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

}  // namespace poroheart
