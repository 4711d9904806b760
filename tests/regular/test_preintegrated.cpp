// Pre-integrated classification for regular grids: the table against the
// model it integrates, the caster against closed forms and the reference, and
// the properties the other modes have (PARC and leaves change nothing).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pvr/core/optical_model.hpp"
#include "pvr/core/sub_image.hpp"
#include "pvr/core/view_order.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/partition.hpp"
#include "pvr/regular/preintegrated_table.hpp"
#include "pvr/regular/ray_caster.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

// A sharp function: nothing to 100, a ramp to 0.4 at 150, a step to 0 at 150.
TransferFunction sharp_tf() {
  return TransferFunction::parse_list("{0 0.1 0.2 0.9 0} {100 0.2 0.9 0.4 0} {150 1 0.5 0.1 0.4} {150 1 0.5 0.1 0}");
}

// The post-classified model integrated by brute force: `n` homogeneous
// sub-steps of a stretch whose scalar runs linearly from a to b.
PremultipliedRgba<double> brute_force(const TransferFunction& tf, double a, double b, double length, int n = 20000) {
  PremultipliedRgba<double> sum;
  for (int i = 0; i < n; ++i) {
    const ColourOpacity co = tf.evaluate(a + (b - a) * (i + 0.5) / n);
    const double alpha = segment_alpha(differential_opacity(co.opacity), length / n, ExponentialModel::Exact);
    composite_over(sum, {co.colour.r * alpha, co.colour.g * alpha, co.colour.b * alpha, alpha});
  }
  return sum;
}

TEST(PreintegratedTable, EqualEndsArePostClassification) {
  const TransferFunction tf = sharp_tf();
  for (double step : {0.25, 1.0, 4.0}) {
    const PreintegratedTable table(tf, step, 0, 150);
    for (int i = 0; i < PreintegratedTable::kFunctionBins; i += 7) {
      const float s = float(150.0 * i / (PreintegratedTable::kFunctionBins - 1));
      const PreintegratedTable::Entry e = table.step(s, s);
      const ColourOpacity co = tf.evaluate(s);
      const double alpha = corrected_opacity(co.opacity, step);
      EXPECT_NEAR(e.alpha, alpha, 1e-4) << "s " << s << " step " << step;
      EXPECT_NEAR(e.r, co.colour.r * alpha, 1e-4) << "s " << s << " step " << step;
    }
  }
}

TEST(PreintegratedTable, StretchesMatchTheModelAcrossASharpStep) {
  const TransferFunction tf = sharp_tf();
  const PreintegratedTable table(tf, 2.0, 0, 150);
  const auto lattice = [](int i) { return 150.0 * i / (PreintegratedTable::kFunctionBins - 1); };
  double worst = 0;
  for (int i = 0; i < PreintegratedTable::kFunctionBins; i += 9) {
    for (int j = 0; j < PreintegratedTable::kFunctionBins; j += 5) {
      const PreintegratedTable::Entry e = table.step(float(lattice(i)), float(lattice(j)));
      const PremultipliedRgba<double> want = brute_force(tf, lattice(i), lattice(j), 2.0);
      worst = std::max({worst, std::abs(e.alpha - want.a), std::abs(e.r - want.r), std::abs(e.g - want.g)});
    }
  }
  EXPECT_LT(worst, 2e-3);
  // Beyond the control points the end values hold: a stretch from 150 up to
  // 300 (opacity 0 there) is clear, one from 140 to 300 is the 140..150 part alone.
  const PreintegratedTable wide(tf, 2.0, 0, 300);
  EXPECT_EQ(wide.step(200, 300).alpha, 0.0f);
  const PremultipliedRgba<double> want = brute_force(tf, 140, 300, 2.0);
  EXPECT_NEAR(wide.stretch(140, 300, 1.0f).alpha, want.a, 5e-3);
  EXPECT_NEAR(table.stretch(140, 300, 1.0f).alpha, want.a, 5e-3);  // split where it leaves the table
}

TEST(PreintegratedTable, OpaqueAndClearExtremes) {
  const TransferFunction opaque = TransferFunction::parse_list("{0 1 1 1 1} {10 1 1 1 1}");
  const PreintegratedTable table(opaque, 0.5, 0, 10);
  const PreintegratedTable::Entry e = table.step(3, 7);
  EXPECT_EQ(e.alpha, 1.0f);
  EXPECT_TRUE(std::isfinite(e.r));
  // A millionth of a step of the capped extinction (kMaxDifferentialOpacity per voxel).
  EXPECT_NEAR(table.stretch(3, 7, 1e-6f).alpha, -std::expm1(-kMaxDifferentialOpacity * 0.5e-6), 1e-4);
  const TransferFunction clear = TransferFunction::parse_list("{0 1 1 1 0} {10 1 1 1 0}");
  const PreintegratedTable none(clear, 0.5, -5, 50);
  EXPECT_EQ(none.step(-5, 50).alpha, 0.0f);
  EXPECT_EQ(none.stretch(3, 3, 0.5f).alpha, 0.0f);
}

Volume ramp_volume(glm::ivec3 dims, float per_voxel_z) {
  Volume v;
  allocate_volume(v, dims, "ramp");
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) v.values[v.index(x, y, z)] = per_voxel_z * float(z);
  v.update_range();
  return v;
}

VolumeRenderSettings preintegrated(double step) {
  VolumeRenderSettings s;
  s.classification = Classification::Preintegrated;
  s.step = step;
  return s;
}

// A slab of constant opacity integrates to its closed form at any step: the
// ray's region is covered exactly, partial stretches included.
TEST(PreintegratedCaster, ConstantSlabIsExactAtAnyStep) {
  Volume slab = ramp_volume({9, 9, 33}, 0.0f);
  for (float& v : slab.values) v = 1.0f;
  slab.update_range();
  for (double opacity : {1e-6, 0.5, 1.0}) {
    const TransferFunction tf({{0.0, glm::dvec3(0.8), opacity}, {2.0, glm::dvec3(0.8), opacity}});
    for (double step : {0.3, 0.5, 2.0, 7.0}) {
      VolumeRenderSettings s = preintegrated(step);
      s.ert = 1.0;
      const RayCaster caster(slab, tf, s);
      const Image image = caster.render(caster.camera(CameraSpec{}, 1, 1));
      const double want = slab_intensity_exact(0.8, opacity, 32.0);
      EXPECT_NEAR(image.at(0, 0).r, want, 2e-5 + 1e-5 * want) << "O " << opacity << " step " << step;
    }
  }
}

// Along a ramp the scalar is linear, as the table assumes: a coarse step
// crosses the sharp transfer function as the reference does, where
// post-classification misses most of it.
TEST(PreintegratedCaster, CoarseStepsThroughASharpFunctionOnARamp) {
  const Volume ramp = ramp_volume({9, 9, 65}, 200.0f / 64);
  const TransferFunction tf = sharp_tf();
  VolumeRenderSettings ref;
  ref.reference = true;
  const RayCaster reference(ramp, tf, ref);
  const CameraSpec view{};  // down the z axis
  const Pixel want = reference.render(reference.camera(view, 1, 1)).at(0, 0);
  VolumeRenderSettings post;
  post.step = 4.0;
  const RayCaster coarse_post(ramp, tf, post), coarse_pre(ramp, tf, preintegrated(4.0));
  const Pixel a = coarse_post.render(coarse_post.camera(view, 1, 1)).at(0, 0);
  const Pixel b = coarse_pre.render(coarse_pre.camera(view, 1, 1)).at(0, 0);
  const double post_error = std::abs(a.a - want.a) + std::abs(a.r - want.r);
  const double pre_error = std::abs(b.a - want.a) + std::abs(b.r - want.r);
  EXPECT_LT(pre_error, 0.01) << "reference alpha " << want.a << ", pre-integrated " << b.a;
  EXPECT_LT(pre_error * 5, post_error) << "post-classified alpha " << a.a;
}

std::vector<CameraSpec> some_views() {
  std::vector<CameraSpec> out(4);
  out[1].rotation_degrees = 90;
  out[2].rotation_axis = {1, 1, 0}, out[2].rotation_degrees = 45;
  out[3].rotation_axis = {1, 2, 3}, out[3].rotation_degrees = 130;
  out[3].projection = Projection::Perspective;
  return out;
}

TEST(PreintegratedCaster, ParcMatchesNaiveOnNeghip) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf");
  for (double step : {0.5, 2.0}) {
    VolumeRenderSettings naive_settings = preintegrated(step);
    naive_settings.presence = false;
    const RayCaster parc(v, tf, preintegrated(step)), naive(v, tf, naive_settings);
    for (const CameraSpec& view : some_views()) {
      VolumeFrameStats ps, ns;
      const Image a = parc.render(parc.camera(view, 96, 96), &ps);
      const Image b = naive.render(naive.camera(view, 96, 96), &ns);
      EXPECT_LE(compare_rgb8(a, b).max_abs, 1.0 / 255 + 1e-9) << "step " << step << " angle " << view.rotation_degrees;
      EXPECT_LT(ps.samples, ns.samples);
    }
  }
}

TEST(PreintegratedCaster, CompositedLeavesEqualTheSingleRender) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf");
  VolumeRenderSettings ref_settings;
  ref_settings.reference = true;
  const RayCaster reference(v, tf, ref_settings);
  for (double step : {0.5, 1.5}) {
    const VolumeRenderSettings settings = preintegrated(step);
    const RayCaster whole(v, tf, settings);
    const BspTree tree = build_bsp(whole.supervoxels(), 5, VolumeBalance::Content);
    for (const CameraSpec& view : some_views()) {
      const Camera camera = whole.camera(view, 80, 72);
      SubImage result;
      bool first = true;
      std::vector<SubImage> parts(tree.leaves.size());
      for (std::size_t l = 0; l < tree.leaves.size(); ++l) {
        const VolumeBlock block = VolumeBlock::for_region(v.dims, tree.voxel_lo(int(l)), tree.voxel_hi(int(l)));
        const Volume data = extract_block(v, block);
        EXPECT_EQ(data.type, v.type);
        const RayCaster caster(data, tf, settings, block);
        const PixelRect rect = caster.footprint(camera);
        parts[l] = {rect, caster.render_rect(camera, rect)};
      }
      for (int leaf : leaves_front_to_back(tree, camera, v.spacing)) {
        result = first ? parts[std::size_t(leaf)] : composite_over(result, parts[std::size_t(leaf)]);
        first = false;
      }
      Image full(camera.width(), camera.height());
      paste(result, full);
      // A stretch crossing a leaf's face is two there, each from the scalar sampled
      // on the face: another approximation of the same integral, as close to the
      // reference as the single render's.
      const Image single = whole.render(camera), ref = reference.render(camera);
      const ImageDifference between = compare_rgb8(full, single);
      const double leaves_error = compare_rgb8(full, ref).rms, single_error = compare_rgb8(single, ref).rms;
      EXPECT_LE(between.rms, 1.0 / 255) << "step " << step << " angle " << view.rotation_degrees;
      EXPECT_LE(leaves_error, single_error * 1.1 + 0.1 / 255) << "step " << step << " angle " << view.rotation_degrees;
      std::printf(
          "[leaves] step %.1f angle %.0f: leaves vs single rms %.2f max %.0f /255; vs reference %.2f and %.2f\n", step,
          view.rotation_degrees, between.rms * 255, between.max_abs * 255, leaves_error * 255, single_error * 255);
    }
  }
}

// Eight rays at a time integrate what one ray at a time does: 8-bit, 16-bit
// and float voxels, PARC and naive, early termination at the default and at
// a low threshold (rays leave their lanes at every step).
TEST(PreintegratedCaster, RayPacketsMatchOneRayAtATime) {
  const Volume bytes = read_volume(test::shared_data("volumes/neghip.slc"));
  Volume wide, floats;
  wide.spacing = floats.spacing = bytes.spacing;
  allocate_volume(wide, bytes.dims, "uint16 neghip", VoxelType::UInt16);
  allocate_volume(floats, bytes.dims, "float neghip");
  for (std::size_t i = 0; i < bytes.voxel_count(); ++i) {
    wide.values_u16[i] = std::uint16_t(bytes.values_u8[i] * 257);
    floats.values[i] = bytes.values_u8[i] + 0.25f;
  }
  wide.update_range();
  floats.update_range();
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf");
  const TransferFunction wide_tf = TransferFunction::parse_list(
      "{2570 0.1 0.2 0.9 0} {10280 0.1 0.5 1 0.03} {23130 0.2 0.9 0.4 0.08} {38550 1 0.75 0.2 0.25} {51400 1 0.25 0.1 "
      "0.5}");
  for (const auto& [v, f] : {std::pair{&bytes, &tf}, {&wide, &wide_tf}, {&floats, &tf}}) {
    for (const bool presence : {true, false}) {
      for (const double ert : {0.995, 0.3}) {
        VolumeRenderSettings packed = preintegrated(1.5);
        packed.presence = presence;
        packed.ert = ert;
        VolumeRenderSettings single = packed, naive = packed;
        single.ray_packets = false;
        naive.presence = false;
        const RayCaster a(*v, *f, packed), b(*v, *f, single), c(*v, *f, naive);
        for (const CameraSpec& view : some_views()) {
          VolumeFrameStats sa, sb, sc;
          const Image ia = a.render(a.camera(view, 96, 80), &sa), ib = b.render(b.camera(view, 96, 80), &sb);
          c.render(c.camera(view, 96, 80), &sc);
          const ImageDifference d = compare_rgb8(ia, ib);
          const std::string what = voxel_type_name(v->type) + (presence ? " parc" : " naive") + " ert " +
                                   std::to_string(ert) + " angle " + std::to_string(view.rotation_degrees);
          EXPECT_LE(d.max_abs, 1.0 / 255 + 1e-9) << what;
          EXPECT_LE(d.rms, 0.02 / 255) << what;
          EXPECT_EQ(sa.rays, sb.rays) << what;
          if (presence && ert > 0.5) {  // beams (ray_beams.hpp) take other stretches, never more than all
            EXPECT_LE(sa.samples, sc.samples) << what;
          } else if (!presence) {
            EXPECT_NEAR(double(sa.samples), double(sb.samples), 1e-3 * double(sb.samples)) << what;
          }
          EXPECT_EQ(sb.rays_in_packets, 0u) << what;
#if defined(__AVX2__) && defined(__FMA__)
          EXPECT_EQ(sa.rays_in_packets, sa.rays) << what;
          if (ert < 0.5) {
            EXPECT_GT(sa.rays_terminated_early, sa.rays / 4) << what;
          }
#endif
        }
      }
    }
  }
}

// Isolated voxels a few pixels across or less than one, each a full
// supervoxel among empty ones: where a beam's axis passes beside them, only
// the dilated grid it walks lets the beam's other rays find them. Magnified,
// minified (squares split down to 4 pixels, or rays walking one by one) and
// in perspective, with beams through supervoxels of half the caster's (k = 4,
// 3) and of the caster's own (k = 1), the packets' image is one ray at a time's.
TEST(PreintegratedCaster, BeamsFindEveryFullSupervoxelTheirRaysMeet) {
  std::mt19937 rng(3);
  Volume v;
  allocate_volume(v, {48, 40, 44}, "sparse");
  for (int n = 0; n < 40; ++n) v.values[std::uniform_int_distribution<std::size_t>(0, v.voxel_count() - 1)(rng)] = 1;
  v.update_range();
  const TransferFunction tf =
      TransferFunction::parse_list("{0 1 1 1 0} {0.1 1 1 1 0} {0.2 1 0.8 0.6 0.6} {1 1 0.5 0.2 1}");
  for (int k : {4, 3, 1}) {
    VolumeRenderSettings packed = preintegrated(0.5);
    packed.supervoxel = k;
    VolumeRenderSettings single = packed, naive = packed;
    single.ray_packets = false;
    naive.presence = false;
    const RayCaster a(v, tf, packed), b(v, tf, single), c(v, tf, naive);
    std::uint64_t packed_samples = 0, single_samples = 0;
    for (CameraSpec view : some_views()) {
      for (double zoom : {0.4, 1.0, 3.0, 9.0}) {
        view.zoom = zoom;
        VolumeFrameStats sa, sb, sc;
        const Image ia = a.render(a.camera(view, 120, 100), &sa), ib = b.render(b.camera(view, 120, 100), &sb);
        c.render(c.camera(view, 120, 100), &sc);
        const ImageDifference d = compare_rgb8(ia, ib);
        const std::string what = "k " + std::to_string(k) + " angle " + std::to_string(view.rotation_degrees) +
                                 " zoom " + std::to_string(zoom);
        EXPECT_LE(d.max_abs, 1.0 / 255 + 1e-9) << what;
        int lit = 0;
        for (int y = 0; y < ib.height(); ++y)
          for (int x = 0; x < ib.width(); ++x) lit += ib.at(x, y).a > 0.0f;
        EXPECT_GT(lit, 0) << what;  // some voxel is in view
        // Beams through the caster's own supervoxels take the rays' own stretches and some empty ones;
        // through finer ones, they may take fewer. Never more than the rays without PARC.
        if (k == 1) {
          EXPECT_GE(double(sa.samples), double(sb.samples) * (1 - 1e-3)) << what;
        }
        EXPECT_LE(sa.samples, sc.samples) << what;
        packed_samples += sa.samples, single_samples += sb.samples;
      }
    }
#if defined(__AVX2__) && defined(__FMA__)
    EXPECT_NE(packed_samples, single_samples) << "k " << k;  // the beams were taken (not the rays' own walks)
#endif
  }
}

// A volume larger than the caches (here 21.8 MB of float voxels) is sampled
// with prefetches a few steps ahead of each lane: the same integral still.
TEST(PreintegratedCaster, RayPacketsOverALargeVolumeMatchOneRayAtATime) {
  const Volume v = read_volume("gen:blobs:176");
  ASSERT_GT(v.voxel_count() * v.bytes_per_voxel(), std::size_t(16) << 20);
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/blobs.tf");
  VolumeRenderSettings packed = preintegrated(1.5);
  VolumeRenderSettings single = packed;
  single.ray_packets = false;
  const RayCaster a(v, tf, packed), b(v, tf, single);
  for (const CameraSpec& view : some_views()) {
    VolumeFrameStats sa, sb;
    const Image ia = a.render(a.camera(view, 64, 56), &sa), ib = b.render(b.camera(view, 64, 56), &sb);
    const ImageDifference d = compare_rgb8(ia, ib);
    EXPECT_LE(d.max_abs, 1.0 / 255 + 1e-9) << "angle " << view.rotation_degrees;
    EXPECT_LE(d.rms, 0.02 / 255) << "angle " << view.rotation_degrees;
    EXPECT_GT(sa.samples, 0u);
#if defined(__AVX2__) && defined(__FMA__)
    EXPECT_EQ(sa.rays_in_packets, sa.rays);
#endif
  }
}

TEST(PreintegratedCaster, RefusesTheTaylorModelAndCountsItsTable) {
  VolumeRenderSettings s = preintegrated(1.0);
  s.exponential = ExponentialModel::Taylor;
  EXPECT_THROW(s.validate(), InputError);
  const Volume v = read_volume("gen:blobs:16");
  const TransferFunction tf = sharp_tf();
  const RayCaster post(v, tf, VolumeRenderSettings{}), pre(v, tf, preintegrated(1.0));
  EXPECT_GT(pre.bytes(), post.bytes());  // the table is built only when asked for
}

}  // namespace
}  // namespace pvr
