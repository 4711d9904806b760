#include <gtest/gtest.h>

#include "pvr/core/camera.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

void expect_vec_near(glm::dvec3 a, glm::dvec3 b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Camera, DefaultLooksDownMinusZ) {
  const Camera c(CameraSpec{}, 10.0, 100, 100);
  expect_vec_near(c.forward(), {0, 0, -1});
  const Ray centre = c.ray(50, 50);
  expect_vec_near(centre.direction, {0, 0, -1});
  EXPECT_NEAR(centre.origin.x, 0, 1e-12);
  // Orthographic framing: the image's half width is the bounding radius.
  EXPECT_NEAR(c.ray(0, 50).origin.x, -10.0, 1e-12);
  EXPECT_NEAR(c.ray(50, 0).origin.y, 10.0, 1e-12);  // row 0 is the top
}

TEST(Camera, ZoomShrinksTheFramedRegion) {
  CameraSpec spec;
  spec.zoom = 2.0;
  const Camera c(spec, 10.0, 100, 100);
  EXPECT_NEAR(c.ray(0, 50).origin.x, -5.0, 1e-12);
}

TEST(Camera, RotationAboutYTurnsTheView) {
  CameraSpec spec;
  spec.rotation_degrees = 90;
  const Camera c(spec, 1.0, 10, 10);
  expect_vec_near(c.forward(), {-1, 0, 0});  // eye moved from +Z to +X
  spec.rotation_degrees = 360;
  expect_vec_near(Camera(spec, 1.0, 10, 10).forward(), {0, 0, -1}, 1e-12);
}

TEST(Camera, PerspectiveFitsTheBoundingSphere) {
  CameraSpec spec;
  spec.projection = Projection::Perspective;
  spec.fov_degrees = 60;
  const Camera c(spec, 1.0, 64, 64);
  EXPECT_NEAR(glm::length(c.eye()), 2.0, 1e-12);  // 1 / sin(30 degrees)
  const Ray top = c.ray(32, 0);
  EXPECT_NEAR(std::acos(glm::dot(top.direction, c.forward())), M_PI / 6, 1e-9);
}

TEST(Camera, LookAt) {
  CameraSpec spec;
  spec.look_at = LookAt{{0, 5, 0}, {0, 0, 0}, {0, 0, 1}};
  const Camera c(spec, 1.0, 8, 8);
  expect_vec_near(c.forward(), {0, -1, 0});
}

TEST(Camera, RejectsDegenerateViews) {
  CameraSpec spec;
  spec.look_at = LookAt{{0, 5, 0}, {0, 0, 0}, {0, 1, 0}};
  test::expect_input_error([&] { Camera(spec, 1.0, 8, 8); }, {"parallel"});
  spec.look_at = LookAt{{0, 0, 0}, {0, 0, 0}, {0, 1, 0}};
  test::expect_input_error([&] { Camera(spec, 1.0, 8, 8); }, {"--eye and --center are the same point"});
  CameraSpec axis;
  axis.rotation_axis = {0, 0, 0};
  test::expect_input_error([&] { Camera(axis, 1.0, 8, 8); }, {"rotation axis"});
  CameraSpec fov;
  fov.projection = Projection::Perspective;
  fov.fov_degrees = 180;
  test::expect_input_error([&] { Camera(fov, 1.0, 8, 8); }, {"field of view"});
}

}  // namespace
}  // namespace pvr
