#pragma once
// The reference for the sweep: every pixel's ray is clipped against every
// tetrahedron whose screen box it enters (each face plane in world space), the
// stretches are sorted by distance, and each is integrated numerically
// (reference_integral) — no sweep, no shared screen-space arithmetic, no
// closed forms. For small meshes; its cost is pixels x tetrahedra per row.
#include "pvr/core/image.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/irregular/mesh/tet_mesh.hpp"
#include "pvr/irregular/sweep/mesh_camera.hpp"
#include "pvr/irregular/sweep/mesh_render_settings.hpp"

namespace pvr {

Image render_mesh_reference(const TetMesh& mesh, const TransferFunction& tf, const MeshCamera& camera,
                            const MeshRenderSettings& settings, MeshFrameStats* stats = nullptr,
                            const MeshProgress& progress = {});

}  // namespace pvr
