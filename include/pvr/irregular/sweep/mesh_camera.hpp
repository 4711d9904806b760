#pragma once
// A camera framing a tetrahedral mesh: world points are taken relative to the
// mesh's bounding-box centre (so coordinates offset by 1e6 lose nothing) and
// the view fits the box's bounding sphere, as for regular volumes. A look-at
// view is given in the mesh's own (world) coordinates.
//
// Screen space is (x, y) in pixels, row 0 at the top, and a depth w that is
// affine along every line and plane of the mesh: the camera depth Z for an
// orthographic view, -1/Z for a perspective one (the projective map that turns
// the eye's rays into parallel lines). A quantity linear in world space is
// interpolated in screen space as q = s (orthographic) or q = s w (perspective,
// perspective-correct), and recovered as s = q or q / w.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "pvr/core/camera.hpp"
#include "pvr/irregular/mesh/tet_mesh.hpp"

namespace pvr {

struct ScreenVertex {
  double x, y, w;
};

class MeshCamera {
 public:
  // Where pixel (i, row)'s ray passes: its centre displaced by a fixed offset
  // of about 1e-6 pixel (a simulation of simplicity). Meshes often hold faces
  // in planes through pixel centres (axis-aligned views of grids, symmetric
  // meshes); several edges in such a plane cross a scanline at screen x that
  // agree only to rounding (1e-14 pixel), so a ray exactly in the plane could
  // be inside the tetrahedra on both sides of it. Displaced, it is robustly on
  // one side. Vertices may still lie exactly on a ray or scanline: the sweep's
  // tie rules handle that.
  static constexpr double kSampleDx = 0.7548776662466927 / 1048576.0, kSampleDy = 0.5698402909980532 / 1048576.0;
  static double sample_x(int i) { return i + 0.5 + kSampleDx; }
  static double sample_y(int row) { return row + 0.5 + kSampleDy; }
  // The first row in lo..hi whose scanline is at or below y (hi: none, or y NaN), by the
  // sweep's own comparison (a vertex at or above the scanline has been passed).
  static int first_row_at_or_below(double y, int lo, int hi) {
    if (std::isnan(y)) return hi;
    int r = int(std::ceil(std::clamp(y - sample_y(0), double(lo), double(hi))));
    while (r > lo && sample_y(r - 1) >= y) --r;
    while (r < hi && sample_y(r) < y) ++r;
    return r;
  }

  MeshCamera(const TetMesh& mesh, const CameraSpec& spec, int width, int height);
  // A camera made for the box centred on `centre` (the MPI pipeline's, for the
  // whole mesh: every sub-mesh renders in the same coordinates).
  MeshCamera(glm::dvec3 centre, const Camera& camera) : centre_(centre), camera_(camera) {}

  const Camera& camera() const { return camera_; }
  bool perspective() const { return camera_.projection() == Projection::Perspective; }
  glm::dvec3 centre() const { return centre_; }

  ScreenVertex screen(const glm::dvec3& world) const {
    const glm::dvec3 s = camera_.screen_point(world - centre_);
    return {s.x, s.y, perspective() ? -1.0 / s.z : s.z};
  }
  double camera_depth(const glm::dvec3& world) const {
    return glm::dot(world - centre_ - camera_.eye(), camera_.forward());
  }
  // Whether the mesh can be drawn: always for orthographic views; for
  // perspective ones when every vertex is in front of the eye plane (false
  // when none is). A mesh reaching the eye plane is an InputError, for the
  // sweep and the reference alike.
  bool mesh_in_front(const TetMesh& mesh) const;
  // Screen attribute q of scalar s at depth w, and back.
  double attribute(double s, double w) const { return perspective() ? s * w : s; }
  double scalar(double q, double w) const { return perspective() ? q / w : q; }
  // World length along the ray through pixel (px, py) between depths w0 < w1;
  // `secant` is 1 / cos(angle between that ray and the view axis).
  double length(double w0, double w1, double secant) const {
    return perspective() ? (1.0 / w0 - 1.0 / w1) * secant : w1 - w0;
  }
  double secant(double px, double py) const {
    return perspective() ? 1.0 / glm::dot(camera_.ray(px, py).direction, camera_.forward()) : 1.0;
  }

 private:
  glm::dvec3 centre_;  // before camera_: the look-at is made relative to it
  Camera camera_;
};

}  // namespace pvr
