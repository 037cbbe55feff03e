#pragma once
// Reads an openCARP mesh (openCARP's file formats, https://opencarp.org/documentation):
//   NAME.pts   the number of points on the first line, then one point "x y z" per line;
//   NAME.elem  the number of elements on the first line, then one element per line: its type,
//              its 0-based point indices and an optional integer region tag ("Tt 0 1 2 3 2");
//   a .surf    (one per named boundary surface) the number of faces on the first line (anything
//              after the number is ignored), then "Tr i j k" per line;
//   or a .vtx  a node set: the number of points, "intra" or "extra", then one 0-based point index
//              per line; the surface is made of the mesh's boundary faces whose three points are
//              all in the set.
// Only tetrahedra (Tt) are read for now: an element of another type (Hx, Py, Pr, Oc, Tr, Qd, Ln)
// is refused with its line. Regions are named by their tag ("1", "2", ...; tag 0 when the
// column is absent); surfaces by the names given. Tetrahedra with negative volume get their
// nodes 1 and 2 swapped (the same cell, VTK's orientation); degenerate ones are refused. The
// coordinates stay as written (openCARP's unit is um: the scene's `mesh.scale` converts).
// Fibers come with the `.lon` file (fibers: {lon: NAME.lon}). Throws InputError as FILE:LINE.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh.hpp"

namespace poroheart {

using NamedSurfaceFiles = std::vector<std::pair<std::string, std::filesystem::path>>;

// pts: NAME.pts; NAME.elem must lie next to it.
Mesh read_carp_mesh(const std::filesystem::path& pts, const NamedSurfaceFiles& surfaces);

}  // namespace poroheart
