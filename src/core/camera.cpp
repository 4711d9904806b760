#include "pvr/core/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"

namespace pvr {

glm::dmat3 rotation_matrix(glm::dvec3 axis, double degrees) {
  const double len = glm::length(axis);
  if (!(len > 0.0) || !std::isfinite(len)) throw InputError("rotation axis must be a nonzero finite vector");
  const glm::dvec3 a = axis / len;
  const double rad = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(rad), s = std::sin(rad), t = 1.0 - c;
  // Rodrigues' formula; glm matrices are column-major: m[col][row].
  glm::dmat3 m;
  m[0] = {t * a.x * a.x + c, t * a.x * a.y + s * a.z, t * a.x * a.z - s * a.y};
  m[1] = {t * a.x * a.y - s * a.z, t * a.y * a.y + c, t * a.y * a.z + s * a.x};
  m[2] = {t * a.x * a.z + s * a.y, t * a.y * a.z - s * a.x, t * a.z * a.z + c};
  return m;
}

Camera::Camera(const CameraSpec& spec, double radius, int width, int height)
    : projection_(spec.projection), width_(width), height_(height) {
  if (width < 1 || height < 1) throw InputError("image size must be at least 1x1");
  if (!(radius > 0.0)) throw InputError("camera: volume has no extent");
  if (!(spec.zoom >= kMinZoom && spec.zoom <= kMaxZoom)) {
    throw InputError("zoom must be a positive number from " + format_real(kMinZoom) + " to " + format_real(kMaxZoom) +
                     ", found " + format_real(spec.zoom));
  }
  if (spec.projection == Projection::Perspective && !(spec.fov_degrees > 0.0 && spec.fov_degrees < 180.0)) {
    throw InputError("perspective field of view must be in (0, 180) degrees");
  }
  const double half_fov = spec.fov_degrees * std::numbers::pi / 360.0;
  // Distance at which the bounding sphere just fits the vertical field of view.
  const double distance = spec.projection == Projection::Perspective ? radius / std::sin(half_fov) : 2.0 * radius;

  glm::dvec3 center{0}, up_hint{0, 1, 0};
  if (spec.look_at) {
    eye_ = spec.look_at->eye;
    center = spec.look_at->center;
    up_hint = spec.look_at->up;
  } else {
    const glm::dmat3 r = rotation_matrix(spec.rotation_axis, spec.rotation_degrees);
    eye_ = r * glm::dvec3(0, 0, distance);
    up_hint = r * glm::dvec3(0, 1, 0);
  }
  const glm::dvec3 view = center - eye_;
  if (!(glm::length(view) > 0.0)) {
    throw InputError(
        "--eye and --center are the same point: the look-at view needs the eye away from the point it looks at");
  }
  // Scaled first: the squared length of a far eye's view vector (1e300) overflows.
  forward_ = glm::normalize(view / std::max({std::abs(view.x), std::abs(view.y), std::abs(view.z)}));
  right_ = glm::cross(forward_, up_hint);
  if (!(glm::length(right_) > 1e-12)) {
    throw InputError(spec.look_at ? "--up is parallel to the view direction (from --eye to --center): choose another up"
                                  : "the rotation's up vector is parallel to the view direction");
  }
  right_ = glm::normalize(right_);
  up_ = glm::cross(right_, forward_);
  eye_ += spec.translation;

  const double aspect = double(width) / double(height);
  // Fit the sphere into the shorter image side.
  const double half_short = (spec.projection == Projection::Perspective ? std::tan(half_fov) : radius) / spec.zoom;
  // Extremes of zoom (1e-308, 1e308) leave no finite, nonzero image plane to cast through.
  if (!std::isnormal(half_short) || !std::isnormal(half_short * std::max(aspect, 1.0 / aspect))) {
    throw InputError("zoom " + format_real(spec.zoom) + " is out of range for this view: the image would span " +
                     format_real(2.0 * half_short) +
                     (spec.projection == Projection::Perspective ? " (tangent)" : " units"));
  }
  if (aspect >= 1.0) {
    half_height_ = half_short;
    half_width_ = half_short * aspect;
  } else {
    half_width_ = half_short;
    half_height_ = half_short / aspect;
  }
}

Ray Camera::ray(double x, double y) const {
  const double u = (2.0 * x / width_ - 1.0) * half_width_;
  const double v = (1.0 - 2.0 * y / height_) * half_height_;
  if (projection_ == Projection::Orthographic) return {eye_ + right_ * u + up_ * v, forward_};
  return {eye_, glm::normalize(forward_ + right_ * u + up_ * v)};
}

std::optional<glm::dvec2> Camera::project(glm::dvec3 point) const {
  const glm::dvec3 q = point - eye_;
  double u = glm::dot(q, right_), v = glm::dot(q, up_);
  if (projection_ == Projection::Perspective) {
    const double z = glm::dot(q, forward_);
    if (!(z > 1e-12)) return std::nullopt;
    u /= z;
    v /= z;
  }
  return glm::dvec2((u / half_width_ + 1.0) * 0.5 * width_, (1.0 - v / half_height_) * 0.5 * height_);
}

glm::dvec3 Camera::screen_point(glm::dvec3 point) const {
  const glm::dvec3 q = point - eye_;
  double u = glm::dot(q, right_), v = glm::dot(q, up_);
  const double z = glm::dot(q, forward_);
  if (projection_ == Projection::Perspective) {
    u /= z;
    v /= z;
  }
  return {(u / half_width_ + 1.0) * 0.5 * width_, (1.0 - v / half_height_) * 0.5 * height_, z};
}

}  // namespace pvr
