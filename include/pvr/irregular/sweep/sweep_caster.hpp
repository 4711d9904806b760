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
// their end points computed from the shared edge's upper vertex so that
// neighbouring faces meet at bit-identical points. A 2-D sweep along x visits
// the pixels' sample points (MeshCamera::sample_x: centres displaced by 1e-6
// pixel); a segment covers those with x0 <= x < x1. The segments covering a
// pixel are kept in depth order (DepthOrder), two segments compared in the
// middle of the x-range both cover and, at equal depth, by face number — a
// consistent computational order. Each tetrahedron's two segments along a ray
// bound its stretch of the ray (tetrahedra are convex); outside every
// tetrahedron is empty space, which is how holes, cavities, nonconvex
// boundaries and disconnected pieces are handled. The scalar at each end is
// interpolated perspective-correctly along edges and segments, and the
// stretch is integrated (SegmentIntegration).
//
// Perspective views need the whole mesh in front of the eye: a vertex at or
// behind the eye plane is an InputError, unless every vertex is (nothing is
// drawn). Threads take bands of scanlines, each band with its own sweep started
// by one pass over the tetrahedra crossing its first scanline (reading one
// array of the vertices' screen y, 8 bytes a vertex, made once per frame). With
// SliceUpdate::LockStep each step to the next scanline races the events
// against rebuilding the slice from a TetBoxTree (architecture.md). The
// default, SliceUpdate::Buckets, finds the same slices without events: every
// tetrahedron is filed once a frame under the first scanline with
// y_top <= y (a counting sort) and dropped after the last with y < y_bottom.
#include <functional>
#include <memory>

#include "pvr/core/image.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/irregular/mesh/tet_box_tree.hpp"
#include "pvr/irregular/mesh/tet_mesh.hpp"
#include "pvr/irregular/sweep/mesh_camera.hpp"
#include "pvr/irregular/sweep/mesh_render_settings.hpp"

namespace pvr {

// The unit length a zero settings.unit_length stands for.
double default_unit_length(const TetMesh& mesh);

Image render_mesh_sweep(const TetMesh& mesh, const TransferFunction& tf, const MeshCamera& camera,
                        const MeshRenderSettings& settings, MeshFrameStats* stats = nullptr,
                        const MeshProgress& progress = {}, const TetBoxTree* tree = nullptr);
// settings.slices == LockStep uses `tree` (built from the same mesh), or builds one for the frame.

// Where a ray's stretches inside tetrahedra go. render_mesh_sweep composites
// them into its pixel; a sub-mesh of the MPI pipeline cuts them into stencils
// at its regions' planes (irregular/stencils.hpp). One sink per band of rows,
// used by one thread at a time.
class StretchSink {
 public:
  virtual ~StretchSink() = default;
  // Pixel (x, row)'s ray begins; `secant` as for MeshCamera::length.
  virtual void begin_ray(int x, int row, double secant) = 0;
  // Its next stretch inside a tetrahedron, front to back: screen depths w0 < w1
  // with the scalar's attributes q0, q1 there (MeshCamera::scalar), and its world length > 0.
  virtual void stretch(double w0, double q0, double w1, double q1, double length) = 0;
  // True once the rest of the ray cannot matter (early termination).
  virtual bool ray_done() const = 0;
  virtual void end_ray() = 0;
};

// The sweep of render_mesh_sweep over rows [row_begin, row_end) only, each
// ray's stretches handed to the sink make_sink(band) made for its band.
void sweep_mesh_stretches(const TetMesh& mesh, const MeshCamera& camera, const MeshRenderSettings& settings,
                          int row_begin, int row_end,
                          const std::function<std::unique_ptr<StretchSink>(int band)>& make_sink,
                          MeshFrameStats* stats = nullptr, const TetBoxTree* tree = nullptr);

// The length the pre-integration table is made for: the mean edge of a sample of the tetrahedra.
double typical_stretch_length(const TetMesh& mesh);

}  // namespace pvr
