#pragma once
// Orthographic and perspective cameras looking at a volume centred on the origin.
//
// The default view looks down -Z with +Y up. A view is given either by a
// rotation (axis, angle in degrees) applied to that default camera about the
// origin - as pvrsh's `render rotate X,Y,Z S,E:N` does - or by look-at.
// The view is framed so the volume's bounding sphere fills the image's shorter
// side, so a rotation animation keeps a constant scale.
#include <optional>

#include <glm/glm.hpp>

#include "pvr/core/enum_names.hpp"

namespace pvr {

enum class Projection { Orthographic, Perspective };
inline constexpr EnumNames<Projection, 2> kProjectionNames{
    "projection", {{{Projection::Orthographic, "orthographic"}, {Projection::Perspective, "perspective"}}}};

struct LookAt {
  glm::dvec3 eye{0, 0, 1};
  glm::dvec3 center{0};
  glm::dvec3 up{0, 1, 0};
};

// Beyond these a view frames nothing a pixel can resolve (or everything in one pixel).
constexpr double kMinZoom = 1e-9, kMaxZoom = 1e9;

struct CameraSpec {
  Projection projection = Projection::Orthographic;
  double fov_degrees = 30.0;  // perspective only: vertical field of view
  glm::dvec3 rotation_axis{0, 1, 0};
  double rotation_degrees = 0.0;
  std::optional<LookAt> look_at;  // when set, replaces the rotation
  double zoom = 1.0;              // > 1 magnifies: the framed region shrinks by this factor
  glm::dvec3 translation{0};      // the whole view moved by this (eye and the point looked at alike)
};

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit length
};

class Camera {
 public:
  // bounding_radius: radius of a sphere about the origin enclosing the volume.
  Camera(const CameraSpec& spec, double bounding_radius, int width, int height);

  // Ray through pixel (x, y), with (0, 0) the top-left pixel's corner; pass
  // x + 0.5, y + 0.5 for pixel centres.
  Ray ray(double x, double y) const;
  // Pixel coordinates of a world point (the inverse of ray()); nullopt for a
  // point at or behind a perspective camera's eye plane.
  std::optional<glm::dvec2> project(glm::dvec3 point) const;
  // Pixel coordinates and camera depth Z (distance along forward() from the
  // eye plane) of a world point. Perspective: pixel coordinates are only
  // meaningful for Z > 0; the caller checks.
  glm::dvec3 screen_point(glm::dvec3 point) const;
  glm::dvec3 right() const { return right_; }
  glm::dvec3 up() const { return up_; }

  int width() const { return width_; }
  int height() const { return height_; }
  glm::dvec3 eye() const { return eye_; }
  glm::dvec3 forward() const { return forward_; }
  Projection projection() const { return projection_; }

 private:
  Projection projection_;
  int width_, height_;
  glm::dvec3 eye_, forward_, right_, up_;
  double half_width_, half_height_;  // image-plane half extents (ortho: world units; persp: tangents)
};

// Rotation matrix for `degrees` about `axis` (right-handed); throws InputError on a zero axis.
glm::dmat3 rotation_matrix(glm::dvec3 axis, double degrees);

}  // namespace pvr
