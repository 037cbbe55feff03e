#include "io/pvtu_writer.hpp"

#include <fstream>

#include "core/errors.hpp"
#include "io/xml_escape.hpp"

namespace poroheart::io {
namespace {

void declare(std::ofstream& out, const std::vector<DataArray>& arrays) {
  for (const auto& a : arrays)
    out << "      <PDataArray type=\"Float64\" Name=\"" << xml_escape(a.name) << "\" NumberOfComponents=\""
        << a.components << "\"/>\n";
}

}  // namespace

void write_pvtu(const std::filesystem::path& file, const VtuPiece& layout, const std::vector<std::string>& pieces) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(file.string() + ": cannot write the parallel VTU index");
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "  <PUnstructuredGrid GhostLevel=\"0\">\n"
        << "    <PPointData>\n";
    declare(out, layout.point_data);
    out << "    </PPointData>\n    <PCellData>\n";
    declare(out, layout.cell_data);
    if (!layout.cell_tags.empty()) out << "      <PDataArray type=\"Int32\" Name=\"region\" NumberOfComponents=\"1\"/>\n";
    out << "    </PCellData>\n"
        << "    <PPoints>\n      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n    </PPoints>\n";
    for (const auto& p : pieces) out << "    <Piece Source=\"" << xml_escape(p) << "\"/>\n";
    out << "  </PUnstructuredGrid>\n</VTKFile>\n";
    if (!out) throw InputError(file.string() + ": writing the parallel VTU index failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw InputError(file.string() + ": cannot rename the parallel VTU index into place: " + ec.message());
}

}  // namespace poroheart::io
