#include "io/vtu_writer.hpp"

#include "core/errors.hpp"
#include "core/vtk_quiet.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>  // header-only use of the enum
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <system_error>

namespace poroheart::io {
namespace {


[[noreturn]] void bad_piece(const std::filesystem::path& file, const std::string& what) {
  throw std::invalid_argument("write_vtu " + file.string() + ": " + what);
}

vtkSmartPointer<vtkDoubleArray> make_array(const std::filesystem::path& file, const DataArray& a,
                                           std::size_t count, const char* where) {
  if (a.components < 1) bad_piece(file, std::string(where) + " array '" + a.name + "' has components < 1");
  const std::size_t c = static_cast<std::size_t>(a.components);
  if (a.values.size() != c * count)
    bad_piece(file, std::string(where) + " array '" + a.name + "' has " + std::to_string(a.values.size()) +
                        " values, expected " + std::to_string(c) + " x " + std::to_string(count));
  auto arr = vtkSmartPointer<vtkDoubleArray>::New();
  arr->SetName(a.name.c_str());
  arr->SetNumberOfComponents(a.components);
  arr->SetNumberOfTuples(static_cast<vtkIdType>(count));
  std::copy(a.values.begin(), a.values.end(), arr->GetPointer(0));
  return arr;
}

void check_names(const std::filesystem::path& file, const std::vector<DataArray>& arrays,
                 const char* where, bool has_region) {
  std::set<std::string> seen;
  if (has_region) seen.insert("region");
  for (const DataArray& a : arrays) {
    if (a.name.empty()) bad_piece(file, std::string(where) + " array with an empty name");
    if (!seen.insert(a.name).second)
      bad_piece(file, std::string(where) + " array name '" + a.name + "' used twice" +
                          (a.name == "region" && has_region ? " (\"region\" holds cell_tags)" : ""));
  }
}

// The first 3-component array becomes the active vectors, the first 9- (else 6-) component
// array the active tensors, so that the XML header names them (ParaView's glyph filters).
void set_attributes(vtkDataSetAttributes* attrs, const std::vector<DataArray>& arrays) {
  for (const DataArray& a : arrays)
    if (a.components == 3) { attrs->SetActiveVectors(a.name.c_str()); break; }
  for (int want : {9, 6}) {
    auto it = std::find_if(arrays.begin(), arrays.end(), [&](const DataArray& a) { return a.components == want; });
    if (it != arrays.end()) {
      VtkQuiet quiet;  // should VTK refuse 6-component tensors, it would only complain
      if (attrs->SetActiveTensors(it->name.c_str()) >= 0) break;
    }
  }
}

}  // namespace

void write_vtu(const std::filesystem::path& file, const VtuPiece& piece, Compression compression) {
  // ---- consistency of the piece (caller bugs) ----
  const std::size_t npts = piece.points.size();
  const std::size_t npc = static_cast<std::size_t>(nodes_per_cell(piece.cell_type));
  if (npc == 0 || piece.connectivity.size() % npc != 0)
    bad_piece(file, "connectivity size " + std::to_string(piece.connectivity.size()) +
                        " is not a multiple of " + std::to_string(npc) + " (" +
                        std::string(cell_name(piece.cell_type)) + ")");
  const std::size_t ncells = piece.connectivity.size() / npc;
  for (std::size_t i = 0; i < piece.connectivity.size(); ++i) {
    const std::int64_t n = piece.connectivity[i];
    if (n < 0 || static_cast<std::size_t>(n) >= npts)
      bad_piece(file, "cell " + std::to_string(i / npc) + " refers to node " + std::to_string(n) +
                          " but there are " + std::to_string(npts) + " points");
  }
  if (!piece.cell_tags.empty() && piece.cell_tags.size() != ncells)
    bad_piece(file, "cell_tags has " + std::to_string(piece.cell_tags.size()) + " entries for " +
                        std::to_string(ncells) + " cells");
  check_names(file, piece.point_data, "point", false);
  check_names(file, piece.cell_data, "cell", !piece.cell_tags.empty());

  // ---- the grid ----
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(npts));
  for (std::size_t i = 0; i < npts; ++i) {
    const Eigen::Vector3d& p = piece.points[i];
    points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
  }
  grid->SetPoints(points);

  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(static_cast<vtkIdType>(ncells + 1));
  for (std::size_t c = 0; c <= ncells; ++c)
    offsets->SetValue(static_cast<vtkIdType>(c), static_cast<vtkIdType>(c * npc));
  vtkNew<vtkIdTypeArray> conn;
  conn->SetNumberOfTuples(static_cast<vtkIdType>(piece.connectivity.size()));
  std::copy(piece.connectivity.begin(), piece.connectivity.end(), conn->GetPointer(0));
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);
  grid->SetCells(vtk_cell_type(piece.cell_type), cells);

  for (const DataArray& a : piece.point_data) grid->GetPointData()->AddArray(make_array(file, a, npts, "point"));
  for (const DataArray& a : piece.cell_data) grid->GetCellData()->AddArray(make_array(file, a, ncells, "cell"));
  if (!piece.cell_tags.empty()) {
    vtkNew<vtkIntArray> region;
    region->SetName("region");
    region->SetNumberOfTuples(static_cast<vtkIdType>(ncells));
    std::copy(piece.cell_tags.begin(), piece.cell_tags.end(), region->GetPointer(0));
    grid->GetCellData()->AddArray(region);
  }
  set_attributes(grid->GetPointData(), piece.point_data);
  set_attributes(grid->GetCellData(), piece.cell_data);

  // ---- the file ----
  const std::string name = file.string();
  std::filesystem::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(at_location(name, 0, "cannot write VTU file: directory '" + dir.string() + "' does not exist"));
  if (std::filesystem::is_directory(file, ec))
    throw InputError(at_location(name, 0, "cannot write VTU file: the path is a directory"));

  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(grid);
    writer->SetFileName(tmp.string().c_str());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    switch (compression) {
      case Compression::ZLib: writer->SetCompressorTypeToZLib(); break;
      case Compression::LZ4: writer->SetCompressorTypeToLZ4(); break;
      case Compression::None: writer->SetCompressorTypeToNone(); break;
    }
    writer->SetHeaderTypeToUInt64();
    writer->SetIdTypeToInt64();
    int ok = 0;
    {
      VtkQuiet quiet;
      ok = writer->Write();
    }
    const unsigned long code = writer->GetErrorCode();
    if (!ok || code != vtkErrorCode::NoError) {
      std::filesystem::remove(tmp, ec);
      std::string why;
      if (code > 0 && code < vtkErrorCode::FirstVTKErrorCode)  // VTK stores errno for system errors
        why = std::generic_category().message(static_cast<int>(code));
      else if (code == vtkErrorCode::OutOfDiskSpaceError)
        why = "out of disk space";
      else if (code == vtkErrorCode::CannotOpenFileError)
        why = "cannot open '" + tmp.string() + "'";
      else
        why = "VTK writer failed (error code " + std::to_string(code) + ")";
      throw InputError(at_location(name, 0, "cannot write VTU file: " + why));
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignore;
    std::filesystem::remove(tmp, ignore);
    throw InputError(at_location(name, 0, "cannot write VTU file: rename from '" + tmp.string() +
                                              "' failed: " + ec.message()));
  }
}

}  // namespace poroheart::io
