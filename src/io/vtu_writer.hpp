#pragma once
// Output of one mesh piece with its fields as a VTK XML unstructured grid (.vtu):
// binary appended (raw, not base64) data, zlib compressed, Float64 values, Int64 ids.
// The file is written to "<file>.tmp" and renamed onto `file`, so a reader (ParaView,
// a crash, a concurrent post-processor) never sees a half-written file.
#include "mesh/mesh.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace poroheart::io {

// One named field. values.size() == components * count (count = points or cells), tuple-major
// (all components of entry 0, then entry 1, ...).
// ParaView shows 3 components as a vector and 9 components as a tensor (row-major
// XX XY XZ YX YY YZ ZX ZY ZZ); 6 components are VTK's symmetric tensor order
// XX YY ZZ XY YZ XZ. The first 3-, 9- (or 6-) component array of each kind becomes the
// active vectors / tensors of the file.
struct DataArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

struct VtuPiece {
  std::vector<Eigen::Vector3d> points;
  CellType cell_type = CellType::Tet4;          // one cell type per piece
  std::vector<std::int64_t> connectivity;      // nodes_per_cell(cell_type) per cell, VTK order
  std::vector<DataArray> point_data, cell_data;
  std::vector<int> cell_tags;                   // written as an Int32 cell array "region" (may be empty)
};

// How the appended binary data is compressed: zlib (smallest files), LZ4 (about 20x faster to
// write, files about 1.5x larger), or none. ParaView reads all three.
enum class Compression { ZLib, LZ4, None };

// Writes `piece` to `file` (tmp + atomic rename).
// Throws poroheart::InputError naming the path when the file cannot be written (missing or
// unwritable directory, disk full), std::invalid_argument when the piece is inconsistent
// (sizes, node ids out of range, empty or duplicate array names) -- a bug of the caller.
void write_vtu(const std::filesystem::path& file, const VtuPiece& piece, Compression compression = Compression::ZLib);

}  // namespace poroheart::io
