#pragma once
// Tetrahedral meshes in VTK's XML formats: .vtu (UnstructuredGrid, one or more
// pieces) and .pvtu (PUnstructuredGrid: an index of piece files). The cell types
// the legacy reader takes (tetrahedra, voxels, hexahedra, wedges, pyramids) are
// split the same way (cell_splitting.hpp); ghost cells (vtkGhostType's
// duplicate bit) are left out; points that several pieces share (the same
// position) become one vertex, so the pieces' mesh is the one they were cut from.
#include <functional>
#include <string>
#include <vector>

#include "pvr/io/vtk_xml_image.hpp"  // PieceReads
#include "pvr/irregular/mesh/tet_mesh.hpp"

namespace pvr {

struct VtkMeshIndex {
  std::string path;                // the .vtu or .pvtu
  std::string array;               // the point-data array rendered
  std::vector<std::string> files;  // its pieces' .vtu files (a .vtu: itself)
};

// The index, with `array` (or, when empty, the active scalars or the first
// one-component point-data array) chosen and checked to be there.
VtkMeshIndex read_vtk_mesh_index(const std::string& path, const std::string& array);

// The tetrahedra of the files `pieces` (indices into index.files) merged into
// one finished mesh; with `keep`, only the tetrahedra it accepts (given their
// four vertex positions). What was read goes to `reads`.
using TetFilter = std::function<bool(const std::array<glm::dvec3, 4>&)>;
TetMesh read_vtk_mesh_pieces(const VtkMeshIndex& index, const std::vector<int>& pieces, const TetFilter& keep = {},
                             PieceReads* reads = nullptr);

// What a partition of the pieces needs, read piece by piece: every distinct
// position (a point shared by pieces once), and each piece's points' box.
struct VtkMeshPoints {
  std::vector<glm::dvec3> distinct;
  std::vector<std::pair<glm::dvec3, glm::dvec3>> piece_boxes;  // per file of the index
};
VtkMeshPoints read_vtk_mesh_points(const VtkMeshIndex& index, PieceReads* reads = nullptr);

// The whole mesh.
TetMesh read_vtk_mesh(const std::string& path, const std::string& array);

}  // namespace pvr
