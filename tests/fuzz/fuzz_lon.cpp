// Fuzz target: the openCARP .lon fiber reader (fibers_from_lon). The reader only looks at the
// mesh's cell count, so the mesh is a fixed one of 4 cells (the seeds have 4 element lines).
// It must return one orthonormal frame per cell or throw InputError.
#include <cstddef>
#include <cstdint>

#include "fibers/vector_import.hpp"
#include "fuzz_checks.hpp"

namespace {

poroheart::Mesh four_tets() {
  poroheart::Mesh m;
  m.dim = 3;
  m.X = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.cells.type = poroheart::CellType::Tet4;
  m.cells.nodes = {0, 1, 2, 3, 1, 2, 3, 4, 0, 1, 2, 4, 0, 2, 3, 4};
  m.cells.tags = {1, 1, 1, 1};
  m.facets.type = poroheart::CellType::Tri3;
  m.region_names = {{"tissue", 1}};
  m.source = "four_tets (fuzz harness)";
  keep_whole(m);
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace poroheart;
  static const Mesh mesh = four_tets();
  static fuzz::RemoveOnExit cleanup{fuzz::input_path(".lon")};
  const std::string& path = fuzz::write_input(data, size, ".lon");
  fuzz::expect_ok_or_input_error([&] {
    const FiberField f = fibers_from_lon(mesh, path);
    PH_FUZZ_CHECK(f.location == FiberField::Location::Cell, ".lon gives a per-cell field");
    fuzz::check_fibers(f, mesh);
  }, "fibers_from_lon");
  return 0;
}
