// Fuzz target: the VTU mesh reader (read_vtu_mesh, VTK XML UnstructuredGrid: ASCII, binary,
// appended, compressed) and the VTU fiber import (fibers_from_vtu: point or cell arrays 'fiber' /
// 'sheet'), which reads a second file in a run: here the same input, once on a fixed one-tet mesh
// (the unit tet of the seeds, so that per-node files can match it) and once on the mesh read from
// the input, if any. Each call must return a valid object or throw InputError.
#include <cstddef>
#include <cstdint>

#include "fibers/vector_import.hpp"
#include "fuzz_checks.hpp"
#include "mesh/vtu_reader.hpp"

namespace {

poroheart::Mesh unit_tet() {
  poroheart::Mesh m;
  m.dim = 3;
  m.X = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.cells.type = poroheart::CellType::Tet4;
  m.cells.nodes = {0, 1, 2, 3};
  m.cells.tags = {1};
  m.facets.type = poroheart::CellType::Tri3;
  m.region_names = {{"tissue", 1}};
  m.source = "unit tet (fuzz harness)";
  keep_whole(m);
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace poroheart;
  static const Mesh tet = unit_tet();
  static fuzz::RemoveOnExit cleanup{fuzz::input_path(".vtu")};
  const std::string& path = fuzz::write_input(data, size, ".vtu");
  Mesh mesh;
  bool have_mesh = false;
  fuzz::expect_ok_or_input_error([&] {
    mesh = read_vtu_mesh(path);
    fuzz::check_mesh(mesh);
    have_mesh = true;
  }, "read_vtu_mesh");
  fuzz::expect_ok_or_input_error([&] {
    const FiberField f = fibers_from_vtu(tet, path);
    fuzz::check_fibers(f, tet);
  }, "fibers_from_vtu (unit tet)");
  if (have_mesh)
    fuzz::expect_ok_or_input_error([&] {
      const FiberField f = fibers_from_vtu(mesh, path);
      fuzz::check_fibers(f, mesh);
    }, "fibers_from_vtu");
  return 0;
}
