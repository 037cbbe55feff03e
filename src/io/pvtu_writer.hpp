#pragma once
// The index of a parallel VTU dataset (.pvtu): declares the arrays and names one .vtu piece
// per MPI rank. ParaView opens it like a single dataset.
#include <filesystem>
#include <string>
#include <vector>

#include "io/vtu_writer.hpp"

namespace poroheart::io {

// `layout` gives the arrays (names and components; values unused) exactly as every piece
// has them; pieces are paths relative to the .pvtu's directory. Written to a temporary name
// and renamed.
void write_pvtu(const std::filesystem::path& file, const VtuPiece& layout, const std::vector<std::string>& pieces);

}  // namespace poroheart::io
