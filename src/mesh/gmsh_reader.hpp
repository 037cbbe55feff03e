#pragma once
// Reader for Gmsh .msh files (format 2.x and 4.1, ASCII or binary, either byte order). The file
// is parsed here, not by the Gmsh library (whose reader trusts the counts in a file: a corrupt
// one can make it write out of bounds or crash), with Gmsh's reading of the physical groups.
//
// What is read (Gmsh semantics: only elements that belong to physical groups exist):
//   - dim = highest dimension of the elements in physical groups (3, or 2 for plane strain,
//     in which case every node must have z = 0);
//   - cells  = elements of dimension dim in physical groups, one type per mesh:
//              Tet4, Tet10 or Hex8 in 3D; Tri3 or Quad4 in 2D. cells.tags = physical tag;
//   - facets = elements of dimension dim-1 in physical groups (Tri3/Tri6/Quad4 in 3D,
//              Line2 in 2D), of type facet_type(cells.type); a facet element in several
//              physical groups is emitted once per group. facets.tags = physical tag;
//   - region_names / surface_names from the physical names ("tag<N>" for unnamed groups);
//     physical groups of lower dimension (curves and points in 3D, points in 2D) are ignored;
//   - nodes renumbered 0..n-1 in increasing Gmsh node tag, keeping only the nodes of the
//     kept cells; node order inside cells converted to VTK's (Tet10: swap local 8 and 9).
//
// Every problem with the file is an InputError whose message starts with the path: missing or
// unreadable file, not a .msh file, unsupported format version, a malformed file ("FILE:LINE:
// Gmsh could not read the mesh: ..." saying what was expected there: counts the data does not
// hold, unknown element types, element nodes missing from $Nodes, tags used twice, partitioned
// files), no physical groups, mixed or unsupported element types, a cell in two physical regions,
// a facet with nodes outside the cells, a 2D mesh off the plane z = 0, inverted or degenerate
// cells (corner signed volume for Tet4/Tet10, Jacobian at the centre for Hex8/Quad4, signed area
// for Tri3).
//
// It needs no Gmsh: it may be called from any thread.
#include <string>

#include "mesh/mesh.hpp"

namespace poroheart {

Mesh read_gmsh(const std::string& path);

}  // namespace poroheart
