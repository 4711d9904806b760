#pragma once
// The sweep-plane ray caster of section 4.3 (Lazy Sweep Ray Casting).
//
// A 3-D sweep moves a plane down the screen, one scanline (pixel row centre) at
// a time. Its events are vertices in screen-y order, kept in a priority queue
// that starts with the mesh's external vertices only and is fed lazily: when a
// tetrahedron becomes active (its topmost vertex is passed) its other vertices
// are queued. So there is no global sort and no transformed copy of the mesh;
// the screen coordinates of a vertex are computed where they are needed, and
// only the active tetrahedra keep theirs. All events at or above a scanline
// are processed before it is rendered: a tetrahedron is active on scanline y
// when y_top <= y < y_bottom (ties broken by vertex index), which handles
// vertices lying exactly on scanlines.
//
// On each scanline the active faces cut the plane in segments (x, depth),
// their end points computed from the shared edge's vertices in one canonical
// order so that neighbouring faces meet at bit-identical points. A 2-D sweep
// along x visits pixel centres; a segment covers the pixels with
// x0 <= x < x1 (vertical segments none). The segments covering a pixel are kept
// in depth order (DepthOrder), ties at a shared end point broken by slope and
// then by face number — a consistent computational order. Two consecutive
// segments whose faces belong to one tetrahedron bound a stretch of the ray
// inside it (tetrahedra are convex); other stretches are empty space, which is
// how holes, cavities, nonconvex boundaries and disconnected pieces are handled.
// The scalar at each end is interpolated perspective-correctly along edges and
// segments, and the stretch is integrated (SegmentIntegration).
//
// Perspective views need the whole mesh in front of the eye: a vertex at or
// behind the eye plane is an InputError, unless every vertex is (nothing is
// drawn). Threads take bands of scanlines, each band with its own sweep started
// by one pass over the tetrahedra crossing its first scanline.
#include "pvr/core/image.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/irregular/mesh_camera.hpp"
#include "pvr/irregular/mesh_render_settings.hpp"
#include "pvr/irregular/tet_box_tree.hpp"
#include "pvr/irregular/tet_mesh.hpp"

namespace pvr {

// The unit length a zero settings.unit_length stands for.
double default_unit_length(const TetMesh& mesh);

Image render_mesh_sweep(const TetMesh& mesh, const TransferFunction& tf, const MeshCamera& camera,
                        const MeshRenderSettings& settings, MeshFrameStats* stats = nullptr,
                        const MeshProgress& progress = {}, const TetBoxTree* tree = nullptr);
// settings.slices == LockStep uses `tree` (built from the same mesh), or builds one for the frame.

}  // namespace pvr
