#pragma once
// What every slice update does with an active tetrahedron (internal to
// irregular/): its record, made when it enters the slice, and the exact count
// of distinct edges a scanline crosses (--scanline-stats).
#include <cstdint>
#include <vector>

#include "pvr/irregular/mesh/tet_mesh.hpp"
#include "pvr/irregular/sweep/mesh_camera.hpp"
#include "sweep_types.hpp"

namespace pvr::sweep_detail {

// Tetrahedron t's active record: its vertices' screen positions and
// attributes, and their sweep order.
ActiveTet make_active(const TetMesh& mesh, const MeshCamera& camera, const std::vector<ScreenVertex>& screen,
                      std::uint32_t t);

// The mesh edges the scanline at y crosses (an edge shared by several of the
// active tetrahedra once).
std::int64_t count_edges_crossing(const TetMesh& mesh, const std::vector<ActiveTet>& active, double y);

}  // namespace pvr::sweep_detail
