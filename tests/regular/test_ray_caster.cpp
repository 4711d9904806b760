// The ray caster against equation 7, PARC against the naive caster, and the
// properties that make skipped work free.
#include <gtest/gtest.h>

#include <omp.h>

#include "pvr/io/image_io.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/ray_caster.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

Volume constant_volume(glm::ivec3 dims, float value) {
  Volume v;
  allocate_volume(v, dims, "slab");
  std::fill(v.values.begin(), v.values.end(), value);
  v.update_range();
  return v;
}

TransferFunction neghip_tf() { return TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf"); }

// The eight views of the PARC test: six axis directions and two oblique.
std::vector<CameraSpec> eight_views() {
  std::vector<CameraSpec> views;
  const std::pair<glm::dvec3, double> rotations[] = {{{0, 1, 0}, 0},   {{0, 1, 0}, 90}, {{0, 1, 0}, 180},
                                                     {{0, 1, 0}, 270}, {{1, 0, 0}, 90}, {{1, 0, 0}, -90},
                                                     {{1, 1, 0}, 45},  {{1, 2, 3}, 130}};
  for (auto [axis, angle] : rotations) {
    CameraSpec s;
    s.rotation_axis = axis;
    s.rotation_degrees = angle;
    views.push_back(s);
  }
  return views;
}

// A slab of constant colour and unit opacity O, depth 32 voxels along the view.
struct SlabCase {
  double opacity;
  ExponentialModel model;
  bool reference;
};

class ConstantSlab : public ::testing::TestWithParam<SlabCase> {};

TEST_P(ConstantSlab, MatchesItsClosedForm) {
  const SlabCase c = GetParam();
  const Volume slab = constant_volume({9, 9, 33}, 1.0f);
  const double colour = 0.8;
  const TransferFunction tf({{0.0, glm::dvec3(colour), c.opacity}, {2.0, glm::dvec3(colour), c.opacity}});
  VolumeRenderSettings settings;
  settings.step = 0.5;
  settings.ert = 1.0;  // the closed forms have no early termination
  settings.exponential = c.model;
  settings.reference = c.reference;
  const RayCaster caster(slab, tf, settings);
  VolumeFrameStats stats;
  const Image image = caster.render(caster.camera(CameraSpec{}, 1, 1), &stats);  // one ray down the axis
  ASSERT_EQ(stats.rays, 1u);
  const double step = caster.settings().step;
  const double depth = double(stats.samples) * step;
  EXPECT_NEAR(depth, 32.0, step);
  const double want = c.model == ExponentialModel::Exact ? slab_intensity_exact(colour, c.opacity, depth)
                                                         : slab_intensity_taylor(colour, c.opacity, depth, step);
  const Pixel& p = image.at(0, 0);
  EXPECT_NEAR(p.r, want, 1e-5 * want) << "O=" << c.opacity;
  EXPECT_NEAR(p.a, want / colour, 1e-5 * want / colour);
  EXPECT_TRUE(std::isfinite(p.r) && std::isfinite(p.a));
}

INSTANTIATE_TEST_SUITE_P(
    Equation7, ConstantSlab,
    ::testing::Values(SlabCase{1e-6, ExponentialModel::Exact, false}, SlabCase{0.5, ExponentialModel::Exact, false},
                      SlabCase{0.999999, ExponentialModel::Exact, false}, SlabCase{1.0, ExponentialModel::Exact, false},
                      SlabCase{1e-6, ExponentialModel::Taylor, false}, SlabCase{0.5, ExponentialModel::Taylor, false},
                      SlabCase{0.999999, ExponentialModel::Taylor, false},
                      SlabCase{1.0, ExponentialModel::Taylor, false}, SlabCase{1e-6, ExponentialModel::Exact, true},
                      SlabCase{0.5, ExponentialModel::Exact, true}, SlabCase{0.999999, ExponentialModel::Exact, true},
                      SlabCase{1.0, ExponentialModel::Exact, true}),
    [](const ::testing::TestParamInfo<SlabCase>& info) {
      std::string name = std::string(info.param.reference ? "Reference" : "Fast") +
                         (info.param.model == ExponentialModel::Exact ? "Exact" : "Taylor") + "_O" +
                         std::to_string(info.param.opacity);
      for (char& ch : name)
        if (ch == '.') ch = '_';
      return name;
    });

TEST(Parc, MatchesNaiveOnNeghipWithFewerSamples) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = neghip_tf();
  VolumeRenderSettings parc_settings, naive_settings;
  naive_settings.presence = false;
  const RayCaster parc(v, tf, parc_settings), naive(v, tf, naive_settings);
  for (Projection projection : {Projection::Orthographic, Projection::Perspective}) {
    for (CameraSpec view : eight_views()) {
      view.projection = projection;
      VolumeFrameStats ps, ns;
      const Image a = parc.render(parc.camera(view, 256, 256), &ps);
      const Image b = naive.render(naive.camera(view, 256, 256), &ns);
      const ImageDifference d = compare_rgb8(a, b);
      EXPECT_LE(d.max_abs, 1.0 / 255 + 1e-9) << "axis " << view.rotation_axis.x << view.rotation_axis.y
                                             << view.rotation_axis.z << " angle " << view.rotation_degrees;
      EXPECT_LT(ps.samples, ns.samples);
      EXPECT_LE(ps.rays, ns.rays);  // PARC casts none where the box of full supervoxels projects not
    }
  }
}

TEST(Parc, EmptyTransferFunctionCostsNoSamples) {
  const Volume v = read_volume("gen:blobs:48");
  const TransferFunction transparent = TransferFunction::parse_list("{0 1 1 1 0} {255 1 1 1 0}");
  const RayCaster caster(v, transparent, VolumeRenderSettings{});
  VolumeFrameStats stats;
  const Image image = caster.render(caster.camera(CameraSpec{}, 64, 64), &stats);
  EXPECT_EQ(stats.full_supervoxels, 0u);
  EXPECT_EQ(stats.samples, 0u);
  EXPECT_EQ(stats.rays, 0u);  // nothing is full: no pixel's ray is cast
  EXPECT_EQ(image.width(), 64);
  for (const Pixel& p : image.pixels()) ASSERT_EQ(p.a, 0.0f);
}

// PARC casts rays only where the box of full supervoxels projects, and walks
// them only through that box; the image is the one without PARC, as its
// footprint and its rays are, there and under the other four blocks' boxes.
TEST(Parc, OnlyTheBoxOfFullSupervoxelsCastsRays) {
  Volume v;
  allocate_volume(v, {48, 40, 36}, "one corner");
  for (int z = 4; z < 12; ++z)
    for (int y = 26; y < 37; ++y)
      for (int x = 30; x < 41; ++x) v.values[v.index(x, y, z)] = 100.0f + float(x + y + z);
  v.update_range();
  const TransferFunction tf = TransferFunction::parse_list("{50 1 0.5 0.2 0} {150 1 0.5 0.2 0.4} {200 0.2 0.5 1 0.9}");
  for (const Classification classification : {Classification::Post, Classification::Preintegrated}) {
    VolumeRenderSettings parc_settings, naive_settings;
    parc_settings.classification = naive_settings.classification = classification;
    naive_settings.presence = false;
    const RayCaster parc(v, tf, parc_settings), naive(v, tf, naive_settings);
    for (CameraSpec view : eight_views()) {
      const Camera camera = parc.camera(view, 96, 96);
      const PixelRect box = parc.footprint(camera), region = naive.footprint(camera);
      EXPECT_LT(box.width() * box.height(), region.width() * region.height() / 2);
      VolumeFrameStats ps, ns;
      const Image a = parc.render(camera, &ps), b = naive.render(camera, &ns);
      EXPECT_LT(ps.rays, ns.rays);
      const ImageDifference d = compare_rgb8(a, b);
      EXPECT_LE(d.max_abs, 1.0 / 255 + 1e-9) << "angle " << view.rotation_degrees;
      for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
          if (x < box.x0 || x >= box.x1 || y < box.y0 || y >= box.y1) {
            ASSERT_EQ(b.at(x, y).a, 0.0f);
          }
    }
  }
}

TEST(EarlyRayTermination, OpaqueRegionsStopRays) {
  const Volume slab = constant_volume({17, 17, 65}, 1.0f);
  const TransferFunction opaque({{0.0, glm::dvec3(1.0), 0.9}, {2.0, glm::dvec3(1.0), 0.9}});
  VolumeRenderSettings on, off;
  on.ert = 0.98;
  off.ert = 1.0;
  const RayCaster a(slab, opaque, on), b(slab, opaque, off);
  VolumeFrameStats sa, sb;
  const Image ia = a.render(a.camera(CameraSpec{}, 32, 32), &sa);
  const Image ib = b.render(b.camera(CameraSpec{}, 32, 32), &sb);
  EXPECT_EQ(sa.rays_terminated_early, sa.rays);
  EXPECT_EQ(sb.rays_terminated_early, 0u);
  EXPECT_LT(sa.samples * 4, sb.samples);
  EXPECT_LE(compare_rgb8(ia, ib).max_abs, 0.02 + 1e-9);  // 1 - ert, at most
}

TEST(RayCaster, ThreadCountDoesNotChangeTheImage) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = neghip_tf();
  VolumeRenderSettings s;
  s.shading = Shading::Phong;
  const RayCaster caster(v, tf, s);
  const Camera cam = caster.camera(eight_views()[7], 128, 96);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const Image one = caster.render(cam);
  omp_set_num_threads(std::max(2, threads));
  const Image many = caster.render(cam);
  omp_set_num_threads(threads);
  EXPECT_LE(compare_rgb8(one, many).max_abs, 1.0 / 255 + 1e-9);
}

TEST(RayCaster, AnisotropicSpacingAndShading) {
  const Volume v = read_volume(test::shared_data("volumes/HeadMRVolume.mhd"));
  const TransferFunction tf = TransferFunction::parse_list("{20 1 0.8 0.6 0} {80 1 0.8 0.6 0.1} {255 1 1 1 0.5}");
  for (Shading shading : {Shading::None, Shading::Phong}) {
    VolumeRenderSettings parc, naive;
    parc.shading = naive.shading = shading;
    naive.presence = false;
    const RayCaster a(v, tf, parc), b(v, tf, naive);
    const CameraSpec view = eight_views()[6];
    VolumeFrameStats sa;
    const Image ia = a.render(a.camera(view, 96, 96), &sa);
    const Image ib = b.render(b.camera(view, 96, 96));
    EXPECT_LE(compare_rgb8(ia, ib).max_abs, 1.0 / 255 + 1e-9);
    double coverage = 0;
    for (const Pixel& p : ia.pixels()) coverage += p.a;
    EXPECT_GT(coverage, 100.0);  // the head is there
  }
}

TEST(RayCaster, ImageDoesNotDependOnTheUnitOfLength) {
  // Huge and tiny coordinates: the same volume in metres, micrometres and megametres.
  Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = neghip_tf();
  const CameraSpec view = eight_views()[7];
  const RayCaster unit(v, tf, VolumeRenderSettings{});
  const Image expected = unit.render(unit.camera(view, 96, 96));
  for (double scale : {1e-6, 1e6, 1e9}) {
    Volume scaled = v;
    scaled.spacing = glm::dvec3(scale);
    const RayCaster caster(scaled, tf, VolumeRenderSettings{});
    EXPECT_LE(compare_rgb8(caster.render(caster.camera(view, 96, 96)), expected).max_abs, 1.0 / 255 + 1e-9)
        << "spacing " << scale;
  }
}

TEST(RayCaster, ExtremeAnisotropyStaysFinite) {
  // Voxels 1 : 100,000 in size.
  Volume v = read_volume("gen:blobs:24");
  v.spacing = {1e5, 1e5, 1.0};
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/blobs.tf");
  VolumeRenderSettings parc, naive;
  naive.presence = false;
  parc.shading = naive.shading = Shading::Phong;
  const RayCaster a(v, tf, parc), b(v, tf, naive);
  CameraSpec view;
  view.rotation_axis = {1, 0, 0};
  view.rotation_degrees = 0.0;  // down the short axis
  const Image ia = a.render(a.camera(view, 24, 24)), ib = b.render(b.camera(view, 24, 24));
  for (const Pixel& p : ia.pixels()) ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.a) && p.a <= 1.0f);
  EXPECT_LE(compare_rgb8(ia, ib).max_abs, 1.0 / 255 + 1e-9);
}

TEST(RayCaster, RejectsBadSettings) {
  const Volume v = constant_volume({4, 4, 4}, 1.0f);
  const TransferFunction tf({{0.0, glm::dvec3(1.0), 0.5}});
  VolumeRenderSettings s;
  s.step = 0;
  test::expect_input_error([&] { RayCaster(v, tf, s); }, {"step"});
  s = VolumeRenderSettings{};
  s.ert = -1;
  test::expect_input_error([&] { RayCaster(v, tf, s); }, {"early-termination"});
  s = VolumeRenderSettings{};
  s.supervoxel = 0;
  test::expect_input_error([&] { RayCaster(v, tf, s); }, {"supervoxel"});
}

}  // namespace
}  // namespace pvr
