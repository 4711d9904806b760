// XDMF unstructured grids (io/xdmf_file) as tetrahedral meshes: XYZ points,
// the topology's cells split into tetrahedra as VTK's are (cell_splitting), the
// node scalar to render.
#include <cmath>

#include "pvr/core/number_parsing.hpp"
#include "pvr/io/xdmf_file.hpp"
#include "pvr/irregular/mesh/cell_splitting.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"

namespace pvr {
namespace {

// An XDMF cell type (a Mixed topology's code, or a TopologyType) as VTK's.
int vtk_type_of_code(long long code) {
  switch (code) {
    case 6: return 10;  // Tetrahedron
    case 7: return 14;  // Pyramid
    case 8: return 13;  // Wedge
    case 9: return 12;  // Hexahedron
    default: return 0;
  }
}

int vtk_type_of_topology(const std::string& t) {
  return t == "Tetrahedron" ? 10 : t == "Pyramid" ? 14 : t == "Wedge" ? 13 : t == "Hexahedron" ? 12 : 0;
}

}  // namespace

TetMesh read_xdmf_mesh(const std::string& path, int grid, const std::string& array) {
  const XdmfFile f(path);
  const XdmfGrid& g = f.grids().at(std::size_t(grid));
  if (g.regular())
    throw f.error(g.offset, "grid \"" + g.name + "\" is a " + g.topology + ", a regular grid: render it as a volume");
  TetMesh m;
  m.description = path + (f.temporal() ? " (grid " + std::to_string(grid) + ")" : std::string());
  const std::vector<double> xyz = f.values(g.points, g.points.count(), "the XYZ points");
  const std::size_t points = xyz.size() / 3;
  if (points > std::size_t(kMaxMeshElements)) throw f.error(g.points.offset, "more points than a mesh may hold");
  m.positions.resize(points);
  for (std::size_t i = 0; i < points; ++i) m.positions[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  const std::vector<double> cells = f.values(g.connectivity, g.connectivity.count(), "the topology");
  const auto index = [&](double v) {
    if (!(v >= 0 && v < double(points)) || v != std::floor(v)) {
      throw f.error(g.connectivity.offset,
                    "the topology names point " + format_real(v) + " of " + std::to_string(points));
    }
    return std::uint32_t(v);
  };
  std::vector<std::uint32_t> corners;
  const auto add = [&](int vtk, std::size_t at) {
    corners.clear();
    for (int k = 0; k < vtk_cell_points(vtk); ++k) corners.push_back(index(cells[at + std::size_t(k)]));
    m.dropped_tets += split_vtk_cell(vtk, corners, m.positions, m.tets);
  };
  if (g.topology == "Mixed") {
    // Each cell: its type code, then its points.
    for (std::size_t at = 0; at < cells.size();) {
      const int vtk = vtk_type_of_code((long long)cells[at]);
      if (!vtk) {
        throw f.error(g.connectivity.offset,
                      "a Mixed topology's cell of type " + format_real(cells[at]) +
                          " is not a 3-D cell (6 tetrahedron, 7 pyramid, 8 wedge, 9 hexahedron)");
      }
      if (at + 1 + std::size_t(vtk_cell_points(vtk)) > cells.size())
        throw f.error(g.connectivity.offset, "the Mixed topology ends inside a cell");
      add(vtk, at + 1);
      at += 1 + std::size_t(vtk_cell_points(vtk));
    }
  } else {
    const int vtk = vtk_type_of_topology(g.topology);
    const std::size_t per = std::size_t(vtk_cell_points(vtk));
    if (cells.size() != std::size_t(g.elements) * per) {
      throw f.error(g.connectivity.offset, "NumberOfElements " + std::to_string(g.elements) + " " + g.topology +
                                               " cells need " + std::to_string(std::size_t(g.elements) * per) +
                                               " point indices; the DataItem holds " + std::to_string(cells.size()));
    }
    for (std::size_t at = 0; at < cells.size(); at += per) add(vtk, at);
  }
  const XdmfAttribute& a = f.scalar(g, array);
  const std::vector<double> scalars = f.values(a.data, (long long)points, "attribute \"" + a.name + "\"");
  // Only the points the cells use, in the order the file gives them (as the VTK readers keep them).
  std::vector<std::uint32_t> renumbered(points, std::uint32_t(-1));
  for (const auto& t : m.tets)
    for (std::uint32_t v : t) renumbered[v] = 0;
  std::vector<glm::dvec3> used;
  for (std::size_t i = 0; i < points; ++i) {
    if (renumbered[i] == std::uint32_t(-1)) continue;
    renumbered[i] = std::uint32_t(used.size());
    used.push_back(m.positions[i]);
    m.scalars.push_back(scalars[i]);
  }
  m.positions = std::move(used);
  for (auto& t : m.tets)
    for (std::uint32_t& v : t) v = renumbered[v];
  finish_tet_mesh(m, path);
  return m;
}

}  // namespace pvr
