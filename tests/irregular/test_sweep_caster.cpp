// The sweep-plane caster against the naive reference (issue 5): the shared
// VTK mesh, TetGen-built meshes, a coarse Blunt Fin, in orthographic and
// perspective views including views along the axes.
#include <gtest/gtest.h>

#include <cmath>

#include "pvr/io/image_io.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/sweep/naive_caster.hpp"
#include "pvr/irregular/sweep/sweep_caster.hpp"
#include "test_support.hpp"
#include "tetgen_meshes.hpp"

namespace pvr {
namespace {

struct View {
  const char* name;
  glm::dvec3 axis;
  double degrees;
  bool perspective;
};

const View kViews[] = {
    {"front", {0, 1, 0}, 0, false},    {"side", {0, 1, 0}, 90, false},      {"top", {1, 0, 0}, 90, false},
    {"oblique", {1, 1, 0}, 37, false}, {"persp-front", {0, 1, 0}, 0, true}, {"persp-oblique", {1, 2, 3}, 61, true},
};

TransferFunction ramp_tf(double lo, double hi) {
  const double mid = 0.5 * (lo + hi);
  return TransferFunction({{lo, {0.1, 0.2, 0.9}, 0.02}, {mid, {0.9, 0.8, 0.1}, 0.3}, {hi, {1.0, 0.1, 0.1}, 0.05}});
}

void expect_matches_reference(const TetMesh& mesh, const TransferFunction& tf, int width, int height,
                              MeshRenderSettings settings = {}) {
  for (const View& v : kViews) {
    CameraSpec spec;
    spec.rotation_axis = v.axis;
    spec.rotation_degrees = v.degrees;
    if (v.perspective) spec.projection = Projection::Perspective, spec.fov_degrees = 40;
    const MeshCamera camera(mesh, spec, width, height);
    MeshFrameStats sweep_stats, ref_stats;
    const Image sweep = render_mesh_sweep(mesh, tf, camera, settings, &sweep_stats);
    const Image reference = render_mesh_reference(mesh, tf, camera, settings, &ref_stats);
    const ImageDifference d = compare_rgb8(sweep, reference);
    const ImageDifference f = compare_float(sweep, reference);
    double mean = 0;
    for (const Pixel& p : reference.pixels()) mean += p.a;
    mean /= double(reference.pixels().size());
    EXPECT_LE(d.rms, 1.0 / 255) << v.name;
    EXPECT_LE(d.max_abs, 4.0 / 255 + 1e-9) << v.name;
    if (d.max_abs > 4.0 / 255) {
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const Pixel a = sweep.at(x, y), b = reference.at(x, y);
          if (std::abs(a.a - b.a) > 4.0 / 255 || std::abs(a.r - b.r) > 4.0 / 255)
            ADD_FAILURE() << v.name << " pixel " << x << "," << y << " sweep a " << a.a << " r " << a.r
                          << " reference a " << b.a << " r " << b.r;
        }
    }
    EXPECT_GT(ref_stats.pixels_covered, 0u) << v.name;
    EXPECT_EQ(sweep_stats.pixels_covered, ref_stats.pixels_covered) << v.name;
    std::printf("%-14s rms %.4f/255 max %.1f/255 covered %llu/%llu sweep %.1f ms float max %.2e mean alpha %.3f\n",
                v.name, d.rms * 255, d.max_abs * 255, (unsigned long long)sweep_stats.pixels_covered,
                (unsigned long long)ref_stats.pixels_covered, sweep_stats.wall_seconds * 1e3, f.max_abs, mean);
  }
}

TEST(SweepCaster, SharedVtkMeshMatchesTheReference) {
  const TetMesh mesh = read_tet_mesh(test::shared_data("tets/tetraMesh.vtk"));
  expect_matches_reference(mesh, ramp_tf(mesh.scalar_min, mesh.scalar_max), 96, 80);
}

double edge_ratio(const TetMesh& m) {
  double lo = INFINITY, hi = 0;
  for (const auto& t : m.tets)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const double e = glm::length(m.positions[t[std::size_t(i)]] - m.positions[t[std::size_t(j)]]);
        lo = std::min(lo, e), hi = std::max(hi, e);
      }
  return hi / lo;
}

void expect_tetgen_mesh_matches(const TetMesh& mesh, std::size_t components) {
  std::printf("%s: %zu tetrahedra, %zu components, %zu external faces\n", mesh.description.c_str(), mesh.tets.size(),
              mesh.components, mesh.external_faces);
  EXPECT_EQ(mesh.components, components);
  expect_matches_reference(mesh, ramp_tf(mesh.scalar_min, mesh.scalar_max), 96, 80);
}

// TetGen meshes of the shapes the sweep must take: a cavity, a hole, two
// components, a nonconvex boundary; each against the reference in every view.
struct TetgenCase {
  const char* name;
  TetMesh (*make)(const test::TempDir&);
  std::size_t components;
};

void PrintTo(const TetgenCase& c, std::ostream* os) { *os << c.name; }

class TetgenMeshes : public ::testing::TestWithParam<TetgenCase> {};

TEST_P(TetgenMeshes, MatchTheReference) {
  test::TempDir dir;
  expect_tetgen_mesh_matches(GetParam().make(dir), GetParam().components);
}

INSTANTIATE_TEST_SUITE_P(SweepCaster, TetgenMeshes,
                         ::testing::Values(TetgenCase{"CubeWithCavity", test::cube_with_cavity, 1},
                                           TetgenCase{"Torus", test::torus, 1},
                                           TetgenCase{"TwoDisjointSpheres", test::two_spheres, 2},
                                           TetgenCase{"NonconvexLShape", test::l_shape, 1}),
                         [](const ::testing::TestParamInfo<TetgenCase>& info) { return std::string(info.param.name); });

TEST(SweepCaster, CellsSpanningOneToHundredThousandMatchTheReference) {
  test::TempDir dir;
  const TetMesh mesh = test::graded_cube(dir);
  const double ratio = edge_ratio(mesh);
  std::printf("longest / shortest edge %.3g\n", ratio);
  EXPECT_GE(ratio, 1e5);
  expect_tetgen_mesh_matches(mesh, 1);
  // The lock-step slice update, where most of the mesh lies between two scanlines.
  MeshRenderSettings lock_step;
  lock_step.slices = SliceUpdate::LockStep;
  expect_matches_reference(mesh, ramp_tf(mesh.scalar_min, mesh.scalar_max), 96, 80, lock_step);
  // The events' sweep, likewise.
  MeshRenderSettings sweep;
  sweep.slices = SliceUpdate::Sweep;
  expect_matches_reference(mesh, ramp_tf(mesh.scalar_min, mesh.scalar_max), 96, 80, sweep);
  // Scanline by scanline lock-step and the buckets hold the sweep's active set
  // (and edges), also after rebuilds.
  MeshRenderSettings buckets;
  buckets.slices = SliceUpdate::Buckets;
  sweep.scanline_stats = lock_step.scanline_stats = buckets.scanline_stats = true;
  sweep.threads = lock_step.threads = buckets.threads = 1;
  const MeshCamera camera(mesh, CameraSpec{}, 24, 20);  // few scanlines: the rebuild wins some
  MeshFrameStats a, b, c;
  const Image swept = render_mesh_sweep(mesh, ramp_tf(mesh.scalar_min, mesh.scalar_max), camera, sweep, &a);
  render_mesh_sweep(mesh, ramp_tf(mesh.scalar_min, mesh.scalar_max), camera, lock_step, &b);
  const Image bucketed = render_mesh_sweep(mesh, ramp_tf(mesh.scalar_min, mesh.scalar_max), camera, buckets, &c);
  std::printf("lock-step: %llu of %zu slices rebuilt, %llu events against %llu\n", (unsigned long long)b.slices_rebuilt,
              b.scanlines.size(), (unsigned long long)b.events, (unsigned long long)a.events);
  std::printf("buckets: %llu tetrahedra activated against the sweep's %llu, of %zu\n",
              (unsigned long long)c.activations, (unsigned long long)a.activations, mesh.tets.size());
  EXPECT_GT(b.slices_rebuilt, 0u);
  EXPECT_LT(b.events, a.events);
  // Most of this mesh lies between two of the 20 scanlines: the buckets never touch it.
  EXPECT_EQ(c.events, 0u);
  EXPECT_LT(c.activations * 2, a.activations);
  EXPECT_EQ(compare_float(swept, bucketed).max_abs, 0.0);
  ASSERT_EQ(a.scanlines.size(), b.scanlines.size());
  ASSERT_EQ(a.scanlines.size(), c.scanlines.size());
  for (std::size_t i = 0; i < a.scanlines.size(); ++i) {
    for (const MeshFrameStats* other : {&b, &c}) {
      EXPECT_EQ(a.scanlines[i].active_tets, other->scanlines[i].active_tets) << "row " << a.scanlines[i].row;
      EXPECT_EQ(a.scanlines[i].active_edges, other->scanlines[i].active_edges) << "row " << a.scanlines[i].row;
      EXPECT_EQ(a.scanlines[i].segments, other->scanlines[i].segments) << "row " << a.scanlines[i].row;
    }
  }
}

TEST(SweepCaster, CoarseBluntFinMatchesTheReference) {
  const TetMesh fin = read_plot3d(test::shared_data("plot3d/bluntfinxyz.bin"),
                                  test::shared_data("plot3d/bluntfinq.bin"), "density", nullptr, 3);
  EXPECT_LT(fin.tets.size(), 10000u);
  expect_matches_reference(fin, ramp_tf(fin.scalar_min, fin.scalar_max), 120, 64);
}

// With early termination the stretches counted are the composited ones, in
// every integration: the image sink integrates several at once and drops
// those past the crossing that ended the ray. Counted against a sink that
// composites one stretch at a time and ends the ray by the same rule.
TEST(SweepCaster, EarlyTerminationCountsOnlyTheStretchesComposited) {
  const TetMesh fin = read_plot3d(test::shared_data("plot3d/bluntfinxyz.bin"),
                                  test::shared_data("plot3d/bluntfinq.bin"), "density", nullptr, 2);
  const TransferFunction tf = ramp_tf(fin.scalar_min, fin.scalar_max);
  CameraSpec spec;
  spec.zoom = 2.5;
  const MeshCamera camera(fin, spec, 160, 64);
  struct OneAtATime : StretchSink {
    const SegmentIntegrator& integrate;
    const MeshCamera& camera;
    double ert;
    std::uint64_t& count;
    Rgba acc;
    OneAtATime(const SegmentIntegrator& i, const MeshCamera& c, double e, std::uint64_t& n)
        : integrate(i), camera(c), ert(e), count(n) {}
    void begin_ray(int, int, double) override { acc = {}; }
    void stretch(double w0, double q0, double w1, double q1, double length) override {
      ++count;
      composite_over(acc, integrate(camera.scalar(q0, w0), camera.scalar(q1, w1), length));
    }
    bool ray_done() const override { return acc.a >= ert; }
    void end_ray() override {}
  };
  for (const SegmentIntegration mode :
       {SegmentIntegration::Exact, SegmentIntegration::Midpoint, SegmentIntegration::Preintegrated}) {
    MeshRenderSettings s;
    s.integration = mode;
    s.threads = 1;
    s.ert = 0.9;
    MeshFrameStats stats, all_stats;
    render_mesh_sweep(fin, tf, camera, s, &stats);
    const SegmentIntegrator integrate(tf, default_unit_length(fin), mode, 0.1);
    std::uint64_t one_at_a_time = 0;
    sweep_mesh_stretches(fin, camera, s, 0, 64,
                         [&](int) { return std::make_unique<OneAtATime>(integrate, camera, s.ert, one_at_a_time); });
    s.ert = 1.0;
    render_mesh_sweep(fin, tf, camera, s, &all_stats);
    std::printf("%s: %llu stretches to ert 0.9, %llu without\n", kSegmentIntegrationNames.name(mode).c_str(),
                (unsigned long long)stats.intervals, (unsigned long long)all_stats.intervals);
    EXPECT_EQ(stats.intervals, one_at_a_time) << kSegmentIntegrationNames.name(mode);
    EXPECT_LT(stats.intervals, all_stats.intervals * 9 / 10)
        << kSegmentIntegrationNames.name(mode);  // the rays did end early
  }
}

// The knobs against each other on the coarse Blunt Fin: the two depth orders
// and any thread count give the same image (up to rounding: bands differ);
// midpoint and pre-integrated integration stay within 1/255 RMS of the
// reference (midpoint's worst pixel further); early termination changes pixels by at most 1 - threshold.
TEST(SweepCaster, KnobsAgree) {
  const TetMesh fin = read_plot3d(test::shared_data("plot3d/bluntfinxyz.bin"),
                                  test::shared_data("plot3d/bluntfinq.bin"), "density", nullptr, 2);
  const TransferFunction tf = ramp_tf(fin.scalar_min, fin.scalar_max);
  CameraSpec spec;
  spec.rotation_axis = {1, 0.5, 0};
  spec.rotation_degrees = 25;
  spec.zoom = 2.5;
  const MeshCamera camera(fin, spec, 160, 64);
  MeshRenderSettings base;
  base.ert = 1.0;
  base.threads = 1;
  MeshFrameStats base_stats;
  const Image incremental = render_mesh_sweep(fin, tf, camera, base, &base_stats);
  const Image reference = render_mesh_reference(fin, tf, camera, base);
  double mean_alpha = 0;
  for (const Pixel& p : incremental.pixels()) mean_alpha += p.a / double(incremental.pixels().size());
  std::printf("%zu tetrahedra, %llu of %d pixels covered, mean alpha %.3f\n", fin.tets.size(),
              (unsigned long long)base_stats.pixels_covered, 160 * 64, mean_alpha);
  EXPECT_GT(base_stats.pixels_covered, 160u * 64u / 2);
  EXPECT_GT(mean_alpha, 0.1);
  const auto differ = [&](const Image& a, const Image& b, double rms, double max_abs, const char* what) {
    const ImageDifference d = compare_rgb8(a, b);
    const ImageDifference f = compare_float(a, b);
    std::printf("%-28s rms %.4f/255 max %.1f/255 (float max %.2e)\n", what, d.rms * 255, d.max_abs * 255, f.max_abs);
    EXPECT_LE(d.rms, rms) << what;
    EXPECT_LE(f.max_abs, max_abs) << what;
  };
  differ(incremental, reference, 1.0 / 255, 4.0 / 255, "exact vs reference");
  MeshRenderSettings s = base;
  s.order = DepthOrder::Tree;
  differ(render_mesh_sweep(fin, tf, camera, s), incremental, 1e-6, 1e-6, "tree vs incremental");
  s.order = DepthOrder::Coherent;
  MeshFrameStats coherent_stats;
  differ(render_mesh_sweep(fin, tf, camera, s, &coherent_stats), incremental, 1e-6, 1e-6, "coherent vs incremental");
  EXPECT_LT(coherent_stats.depth_comparisons, base_stats.depth_comparisons);
  s = base;
  s.slices = SliceUpdate::LockStep;
  for (int threads : {1, 2}) {
    s.threads = threads;
    MeshFrameStats stats;
    differ(render_mesh_sweep(fin, tf, camera, s, &stats), incremental, 1e-6, 1e-6, "lock-step vs buckets");
    EXPECT_EQ(stats.intervals, base_stats.intervals);
    EXPECT_GT(stats.box_tree_bytes, 0u);
  }
  // The events' sweep and the buckets (the default) find the same slices: the same image, bit for bit.
  EXPECT_EQ(base.slices, SliceUpdate::Buckets);
  s = base;
  s.slices = SliceUpdate::Sweep;
  for (int threads : {1, 2}) {
    s.threads = threads;
    MeshFrameStats stats;
    const Image swept = render_mesh_sweep(fin, tf, camera, s, &stats);
    differ(swept, incremental, 1e-6, 1e-6, "sweep vs buckets");
    if (threads == 1) {
      EXPECT_EQ(compare_float(swept, incremental).max_abs, 0.0);
    }
    EXPECT_EQ(stats.intervals, base_stats.intervals);
    EXPECT_EQ(stats.segments, base_stats.segments);
    EXPECT_GT(stats.events, 0u);
    EXPECT_EQ(base_stats.events, 0u);
    EXPECT_LE(base_stats.activations, stats.activations);
  }
  for (int threads : {2, 3, 5}) {
    s = base;
    s.threads = threads;
    MeshFrameStats stats;
    differ(render_mesh_sweep(fin, tf, camera, s, &stats), incremental, 1e-6, 1e-6, "threads vs one thread");
    EXPECT_EQ(stats.intervals, base_stats.intervals);
    EXPECT_EQ(stats.pixels_covered, base_stats.pixels_covered);
  }
  s = base;
  s.integration = SegmentIntegration::Midpoint;
  // One sample per stretch: off by a few 1/255 where the transfer function bends inside a cell.
  differ(render_mesh_sweep(fin, tf, camera, s), reference, 1.0 / 255, 16.0 / 255, "midpoint vs reference");
  s.integration = SegmentIntegration::Preintegrated;
  differ(render_mesh_sweep(fin, tf, camera, s), reference, 1.0 / 255, 4.0 / 255, "preintegrated vs reference");
  s = base;
  s.ert = 0.9;
  MeshFrameStats ert_stats;
  const Image early = render_mesh_sweep(fin, tf, camera, s, &ert_stats);
  differ(early, incremental, 1.0, 0.1 + 1e-6, "ert 0.9 vs none");
  EXPECT_LE(ert_stats.intervals, base_stats.intervals);

  // Scanline statistics add up to the frame's, for either slice update.
  for (SliceUpdate slices : {SliceUpdate::Buckets, SliceUpdate::Sweep}) {
    s = base;
    s.slices = slices;
    s.scanline_stats = true;
    MeshFrameStats lines;
    render_mesh_sweep(fin, tf, camera, s, &lines);
    std::uint64_t events = 0, segments = 0, edges = 0;
    for (const ScanlineStats& l : lines.scanlines) events += l.events, segments += l.segments, edges += l.active_edges;
    EXPECT_EQ(events, lines.events) << to_string(slices);
    EXPECT_EQ(segments, lines.segments) << to_string(slices);
    EXPECT_GT(edges, 0u) << to_string(slices);
  }
}

}  // namespace
}  // namespace pvr
