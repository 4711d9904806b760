#pragma once
// Splitting VTK's linear cells into tetrahedra so that neighbouring cells agree
// on their shared faces: every quadrilateral face is cut along the diagonal
// through its smallest vertex — smallest by position (x, then y, then z; the
// index breaks ties), a rule both cells sharing the face apply alike even when
// they come from pieces that number their points apart — and the cell is the
// cone from its smallest vertex over the
// triangles of the faces not containing it (a convex cell is star-shaped from
// any vertex). A hexahedron gives 6 tetrahedra, a wedge 3, a pyramid 2.
// Tetrahedra repeating a vertex (cells collapsed by repeated points) are left
// out; the others are returned positively oriented.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace pvr {

// VTK cell types read: tetra 10, voxel 11, hexahedron 12, wedge 13, pyramid 14.
bool is_splittable_vtk_cell(int vtk_type);
int vtk_cell_points(int vtk_type);  // points a cell of that type lists

// Appends the cell's tetrahedra to `out`; returns how many collapsed ones were left out.
std::size_t split_vtk_cell(int vtk_type, std::span<const std::uint32_t> points,
                           const std::vector<glm::dvec3>& positions, std::vector<std::array<std::uint32_t, 4>>& out);

}  // namespace pvr
