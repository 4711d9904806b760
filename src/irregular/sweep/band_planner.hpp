#pragma once
// How the sweep's threads share an image (internal to irregular/): the rows a
// mesh can cover, and bands of rows of about equal work, one sweep each.
#include <utility>
#include <vector>

#include "pvr/irregular/mesh/tet_mesh.hpp"
#include "pvr/irregular/sweep/mesh_camera.hpp"

namespace pvr::sweep_detail {

// Rows [lo, hi) that the mesh's screen box can reach.
std::pair<int, int> covered_rows(const TetMesh& mesh, const MeshCamera& camera, int height);

// Bands' first rows (and row_hi last) of about equal work for `threads`. A row's
// work is estimated from the vertices whose events fall in it and the
// tetrahedra crossing it, each by its width in pixels, from the vertices'
// screen positions (project_vertices).
std::vector<int> balanced_bands(const TetMesh& mesh, const MeshCamera& camera, int row_lo, int row_hi, int bands,
                                int threads, const std::vector<ScreenVertex>& screen);

// Every vertex's screen position, projected once a frame on `threads`: the
// sweeps read it instead of projecting a vertex for each tetrahedron around it.
void project_vertices(const TetMesh& mesh, const MeshCamera& camera, int threads, std::vector<ScreenVertex>& screen);

}  // namespace pvr::sweep_detail
