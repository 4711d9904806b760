#pragma once
// Readers for tetrahedral meshes (formats in docs/formats.md). Each returns a
// finished mesh (finish_tet_mesh) or throws InputError naming the file and the
// line or byte offset.
//   .tet        the dissertation's format, Geomview-OFF-like: "TET", counts, x y z s, i j k l
//   .node/.ele  TetGen (either name; the scalar is the first point attribute)
//   .vtk        legacy VTK UNSTRUCTURED_GRID, ASCII or BINARY, tetrahedra (cell type 10),
//               the first POINT_DATA SCALARS array
//   .vtu .pvtu  VTK XML UnstructuredGrid (vtk_xml_mesh.hpp)
#include <array>
#include <string>

#include "pvr/core/format_registry.hpp"
#include "pvr/irregular/mesh/tet_mesh.hpp"

namespace pvr {

// The most vertices, tetrahedra or cells a mesh file may claim.
inline constexpr long long kMaxMeshElements = 1ll << 31;

TetMesh read_tet_file(const std::string& path);
TetMesh read_tetgen(const std::string& path);
TetMesh read_vtk_unstructured(const std::string& path);
// An XDMF file's unstructured grid `grid` (io/xdmf_file), its node scalar `array` (empty: the first).
TetMesh read_xdmf_mesh(const std::string& path, int grid, const std::string& array);

// Every mesh format read by name, one row each (PLOT3D grids come with their Q
// file: read_plot3d, mesh_source.hpp).
const FormatRegistry<TetMesh>& mesh_formats();

// By its format (.vtu and .pvtu: vtk_xml_mesh.hpp, where `array` names the
// point-data array; empty: the active scalars).
TetMesh read_tet_mesh(const std::string& path, const std::string& array = "");

// Whether the dataset is a mesh by its name (and, for .vtk, its DATASET line:
// other .vtk files are volumes); a time series by its first step's.
bool is_mesh_dataset(const std::string& path);

}  // namespace pvr

namespace pvr {

// The quantities read_plot3d renders.
inline constexpr std::array<const char*, 7> kPlot3dFields = {"density",    "pressure",   "velocity", "x-momentum",
                                                             "y-momentum", "z-momentum", "energy"};

// NASA PLOT3D, one 3-D grid, whole layout, big-endian, no record markers
// (../shared/data/README.md): the XYZ file (int32 ni nj nk, then X, Y, Z as
// float32, optionally an int32 IBLANK array: 0 blanks a point) and the Q file
// (int32 ni nj nk, float32 fsmach alpha re time, then density, x/y/z momentum,
// stagnation energy). Trailing bytes are allowed. Each hexahedron becomes five
// tetrahedra, the two ways alternating like a checkerboard so that shared faces
// get the same diagonal (Figure 21); hexahedra touching a blanked point are left
// out, and degenerate (zero-volume) tetrahedra of collapsed cells are dropped
// and counted in `dropped_tets`. `field`: density, pressure (gamma 1.4),
// velocity (magnitude), x-momentum, y-momentum, z-momentum or energy.
// `stride` > 1 keeps every stride-th grid line along each axis (and the last),
// a coarser mesh of the same domain.
TetMesh read_plot3d(const std::string& xyz_path, const std::string& q_path, const std::string& field,
                    std::size_t* dropped_tets = nullptr, int stride = 1);

}  // namespace pvr
