#pragma once
// How the sweep's threads share an image (internal to irregular/): the rows a
// mesh can cover, and bands of rows of about equal work, one sweep each.
#include <utility>
#include <vector>

#include "pvr/irregular/mesh_camera.hpp"
#include "pvr/irregular/tet_mesh.hpp"

namespace pvr::sweep_detail {

// Rows [lo, hi) that the mesh's screen box can reach.
std::pair<int, int> covered_rows(const TetMesh& mesh, const MeshCamera& camera, int height);

// Bands' first rows (and row_hi last) of about equal work for `threads`. A row's
// work is estimated from the vertices whose events fall in it and the
// tetrahedra crossing it, each by its width in pixels; one parallel pass over
// the vertices' screen positions, whose y (left in vertex_y) the bands' starts
// then read instead of projecting again.
std::vector<int> balanced_bands(const TetMesh& mesh, const MeshCamera& camera, int row_lo, int row_hi, int bands, int threads,
                                std::vector<double>& vertex_y);

}  // namespace pvr::sweep_detail
