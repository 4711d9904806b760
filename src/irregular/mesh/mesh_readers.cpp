// The mesh formats' registry: one row a format.
#include <fstream>

#include "pvr/core/error.hpp"
#include "pvr/io/time_series.hpp"
#include "pvr/io/xdmf_file.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/mesh/vtk_xml_mesh.hpp"

namespace pvr {
namespace {

// A legacy .vtk file is a mesh when its DATASET line (after the three header lines) says UNSTRUCTURED_GRID.
bool vtk_unstructured(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int i = 0; i < 16 && std::getline(in, line); ++i)
    if (line.rfind("DATASET", 0) == 0) return line.find("UNSTRUCTURED_GRID") != std::string::npos;
  return false;
}

template <TetMesh (*Read)(const std::string&)>
TetMesh one_field(const std::string& path, const std::string&) {
  return Read(path);
}

}  // namespace

const FormatRegistry<TetMesh>& mesh_formats() {
  static const FormatRegistry<TetMesh> registry(
      "mesh", {
                  {"PVR tetrahedra",
                   {".tet"},
                   "the dissertation's format: TET, counts, x y z s, i j k l",
                   0,
                   one_field<read_tet_file>,
                   {},
                   {}},
                  {"TetGen",
                   {".node", ".ele"},
                   "either name: the points (their first attribute the scalar) and tetrahedra",
                   0,
                   one_field<read_tetgen>,
                   {},
                   {}},
                  {"legacy VTK unstructured grid",
                   {".vtk"},
                   "UNSTRUCTURED_GRID 4.2 or 5.1, ASCII or BINARY: tetrahedra, voxels, hexahedra, wedges, pyramids",
                   0,
                   one_field<read_vtk_unstructured>,
                   {},
                   vtk_unstructured},
                  {"VTK XML unstructured grid",
                   {".vtu"},
                   "UnstructuredGrid: any point-data array (--array), cells as legacy",
                   kHoldsArrays,
                   read_vtk_mesh,
                   {},
                   {}},
                  {"XDMF",
                   {".xdmf", ".xmf"},
                   "XDMF 3 over HDF5: Tetrahedron, Hexahedron, Wedge, Pyramid or Mixed cells, XYZ points, node "
                   "scalars (--array); a temporal collection is a time series",
                   kHoldsArrays | kHoldsTimeSteps,
                   [](const std::string& path, const std::string& array) { return read_xdmf_mesh(path, 0, array); },
                   {},
                   [](const std::string& path) { return !XdmfFile(path).grids().front().regular(); }},
                  {"VTK XML parallel unstructured grid",
                   {".pvtu"},
                   "PUnstructuredGrid: pieces in .vtu files, read in place by the ranks that need them",
                   kHoldsArrays | kHoldsPieces,
                   read_vtk_mesh,
                   {},
                   {}},
              });
  return registry;
}

TetMesh read_tet_mesh(const std::string& path, const std::string& array) { return mesh_formats().read(path, array); }

bool is_mesh_dataset(const std::string& path) {
  // A series is of the kind of its first step's file (its steps must all be of that kind).
  if (is_time_series(path)) return mesh_formats().owns(read_time_series(path).steps.front().files.front());
  return mesh_formats().owns(path);
}

}  // namespace pvr
