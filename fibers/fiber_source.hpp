#pragma once
// A fiber source: where a scene's fiber field comes from, named in its `fibers` block (a rule, or a
// file). Each source is one file in fibers/sources/ and one line in fibers/sources/register.cpp
// (Registry<FiberSource>, family "fiber source"); its parameters and keys are declared there, so
// `poroheart models` lists them.
//   fibers: {rule: ellipsoid, ...} | {rule: ldrb, ...}    a rule (the registry name)
//   fibers: {file: F.vtu} | {lon: F.lon} | {dti: F.nii.gz}  a file (sources vtu, lon, dti)
#include <mpi.h>

#include "core/errors.hpp"
#include "core/registry.hpp"
#include "fibers/fiber_field.hpp"

namespace poroheart {

class FiberSource {
 public:
  virtual ~FiberSource() = default;
  // The field on this rank's part of the mesh (its cells, its nodes, or a rule); InputError at
  // the source's block on bad input. Collective over comm.
  virtual FiberField build(const Mesh& mesh, MPI_Comm comm) const = 0;
};

// Runs a file import; an InputError from inside the file (its lines, its values) is reported at
// the config block that named the file.
template <class Read>
FiberField import_at(const ConfigNode& block, Read&& read) {
  try {
    return read();
  } catch (const InputError& e) {
    block.fail(e.what());
  }
  return {};
}

// The built-in fiber sources (fibers/sources/register.cpp).
void register_fiber_sources(Registry<FiberSource>& r);

}  // namespace poroheart
