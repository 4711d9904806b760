#pragma once
// Readers for tetrahedral meshes (formats in docs/formats.md). Each returns a
// finished mesh (finish_tet_mesh) or throws InputError naming the file and the
// line or byte offset.
//   .tet        the dissertation's format, Geomview-OFF-like: "TET", counts, x y z s, i j k l
//   .node/.ele  TetGen (either name; the scalar is the first point attribute)
//   .vtk        legacy VTK UNSTRUCTURED_GRID, ASCII or BINARY, tetrahedra (cell type 10),
//               the first POINT_DATA SCALARS array
#include <string>

#include "pvr/irregular/tet_mesh.hpp"

namespace pvr {

TetMesh read_tet_file(const std::string& path);
TetMesh read_tetgen(const std::string& path);
TetMesh read_vtk_unstructured(const std::string& path);

// By extension.
TetMesh read_tet_mesh(const std::string& path);

}  // namespace pvr
