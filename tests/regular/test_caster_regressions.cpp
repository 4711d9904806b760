// Bug 4 of the reliability issue (a signed overflow from huge sample indices),
// on the inputs that found it, and a transfer function beyond float range (the
// other bugs: tests/io, tests/tin). In a PVR_SANITIZE build (ASan + UBSan,
// halting on the first report) each failed before its fix; in a release build
// they also guard the clear errors.
#include <gtest/gtest.h>

#include <cmath>

#include "pvr/io/procedural_volume.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/ray_caster.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

TEST(CrashRegressions, TransferFunctionBeyondFloatRangeRendersItsColour) {
  // A finite span far beyond the float samples' range: the table clamps to it,
  // and every sample of the volume lies near the middle, where the TF is grey.
  const TransferFunction tf({{-1e300, glm::dvec3(0), 0.5}, {1e300, glm::dvec3(1), 0.5}});
  const ColourOpacity nan = tf.evaluate(std::nan(""));
  EXPECT_EQ(nan.opacity, 0.5);  // NaN takes the first point, never an index
  const Volume volume = make_procedural_volume("gen:blobs:16");
  VolumeRenderSettings settings;
  const RayCaster caster(volume, tf, settings);
  const Image image = caster.render(caster.camera(CameraSpec{}, 16, 16));
  const Pixel centre = image.at(8, 8);
  EXPECT_GT(centre.a, 0.5);
  EXPECT_NEAR(centre.r, 0.5 * centre.a, 0.01);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_TRUE(std::isfinite(image.at(x, y).a));
}

// 4. long(ceil(t / dt)) of a huge value: from --zoom 1e-308 and from spacings
// of 1e-308 or 4e-320 in a header.
TEST(CrashRegressions, ExtremeZoomIsRefused) {
  const Volume volume = make_procedural_volume("gen:blobs:16");
  const TransferFunction tf({{0.0, glm::dvec3(1), 0.0}, {1.0, glm::dvec3(1), 1.0}});
  const RayCaster caster(volume, tf, VolumeRenderSettings{});
  for (const double zoom : {1e-308, 1e308}) {
    CameraSpec spec;
    spec.zoom = zoom;
    test::expect_input_error([&] { caster.camera(spec, 16, 16); },
                             {"zoom must be a positive number", "1e-09 to 1e+09"});
    spec.projection = Projection::Perspective;
    test::expect_input_error([&] { caster.camera(spec, 16, 16); }, {"zoom must be a positive number"});
  }
  CameraSpec far;
  far.look_at = LookAt{{0, 0, 1e300}, {0, 0, 0}, {0, 1, 0}};
  test::expect_input_error([&] { caster.render(caster.camera(far, 16, 16)); }, {"too far to sample"});
}

std::string nrrd_with_spacings(const test::TempDir& dir, const std::string& name, const std::string& spacings) {
  return dir.write(name, "NRRD0005\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nspacings: " + spacings +
                             "\nencoding: raw\n\n" + std::string(64, '\x40'));
}

TEST(CrashRegressions, ExtremeSpacingsAreRefused) {
  test::TempDir dir;
  test::expect_input_error([&] { read_volume(nrrd_with_spacings(dir, "denormal.nrrd", "1 1 4e-320")); },
                           {"denormal.nrrd", "line 5", "4e-320", "too small"});
  test::expect_input_error([&] { read_volume(nrrd_with_spacings(dir, "subnormal.nrrd", "1 1 1e-308")); },
                           {"subnormal.nrrd", "line 5", "1e-308", "too small"});
  test::expect_input_error([&] { read_volume(nrrd_with_spacings(dir, "huge.nrrd", "1e308 1e308 1e308")); },
                           {"huge.nrrd", "extent overflows"});
  // Normal doubles whose squares underflow: the camera saw no extent ("camera: volume has no extent", no file).
  test::expect_input_error([&] { read_volume(nrrd_with_spacings(dir, "tiny.nrrd", "1e-300 1e-300 1e-300")); },
                           {"tiny.nrrd", "spacing 1e-300", "too small to frame"});
  // 1e-300 is a normal double, but a step in its units takes 1e300 samples a ray.
  const Volume thin = read_volume(nrrd_with_spacings(dir, "thin.nrrd", "1 1 1e-300"));
  const TransferFunction tf({{0.0, glm::dvec3(1), 0.0}, {255.0, glm::dvec3(1), 1.0}});
  test::expect_input_error([&] { RayCaster(thin, tf, VolumeRenderSettings{}); },
                           {"samples per ray", "limit", "--step"});
}

TEST(CrashRegressions, TinyStepIsRefusedNotRun) {
  const Volume volume = make_procedural_volume("gen:blobs:16");
  const TransferFunction tf({{0.0, glm::dvec3(1), 0.0}, {1.0, glm::dvec3(1), 1.0}});
  VolumeRenderSettings settings;
  settings.step = 1e-9;
  test::expect_input_error([&] { RayCaster(volume, tf, settings); }, {"--step 1e-09", "samples per ray"});
}

}  // namespace
}  // namespace pvr
