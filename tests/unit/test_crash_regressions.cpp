// The five bugs of the reliability issue, each on the input that found it. In a
// PVR_SANITIZE build (ASan + UBSan, halting on the first report) each of these
// failed before its fix: a use-after-free, a heap overflow, an out-of-bounds read,
// a signed overflow, a hang. In a release build they also guard the clear errors.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>

#include "pvr/io/height_field.hpp"
#include "pvr/io/procedural_volume.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/irregular/mesh_readers.hpp"
#include "pvr/regular/ray_caster.hpp"
#include "pvr/tin/greedy_cuts.hpp"
#include "pvr/tin/greedy_insertion.hpp"
#include "pvr/tin/tin_checker.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

std::string bad_input(const std::string& name) { return std::string(PVR_SOURCE_DIR) + "/../shared/bad/" + name; }

// 1. Greedy-Cuts held a reference into its per-polygon queues across calls that
// grow them (valid input, default options).
TEST(CrashRegressions, GreedyCutsOnTheEscarpmentKeepsEpsilon) {
  const HeightField dem = read_height_field(test::shared_data("terrain/landlab_west_bijou_escarpment_129x67.asc"));
  for (const Feasibility f : {Feasibility::Weak, Feasibility::Strong}) {
    GreedyCutsOptions options;
    options.epsilon = 1.0;
    options.feasibility = f;
    const Tin tin = greedy_cuts_tin(dem, options);
    const TinCheck check = check_tin(dem, tin);
    EXPECT_TRUE(check.covers_exactly_once()) << check.first_problem;
    EXPECT_LE(check.max_error, 1.0 + 1e-9);
    EXPECT_GT(tin.triangles.size(), 10u);
  }
}

// 2. USGS profiles at y = 1e300: the row count overflowed an int and rows were
// written past the grid.
TEST(CrashRegressions, UsgsProfilesFarApartAreRefused) {
  const std::string path = bad_input("repro_usgs_y1e300.dem");
  test::expect_input_error([&] { read_usgs_dem(path); }, {"repro_usgs_y1e300.dem", "profiles span y", "too many rows"});
}

// 3. Control points at -1e308 and 1e308: an infinite span made the table's
// scalars NaN and upper_bound ran off the end.
TEST(CrashRegressions, TransferFunctionSpanningMoreThanADoubleIsRefused) {
  const std::string path = bad_input("repro_tf_huge.tf");
  test::expect_input_error([&] { TransferFunction::read_file(path); },
                           {"repro_tf_huge.tf", "control point 2", "span more than the largest double"});
}

TEST(CrashRegressions, TransferFunctionBeyondFloatRangeRendersItsColour) {
  // A finite span far beyond the float samples' range: the table clamps to it,
  // and every sample of the volume lies near the middle, where the TF is grey.
  const TransferFunction tf({{-1e300, glm::dvec3(0), 0.5}, {1e300, glm::dvec3(1), 0.5}});
  const ColourOpacity nan = tf.evaluate(std::nan(""));
  EXPECT_EQ(nan.opacity, 0.5);  // NaN takes the first point, never an index
  const Volume volume = make_procedural_volume("gen:blobs:16");
  RenderSettings settings;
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
  const RayCaster caster(volume, tf, RenderSettings{});
  for (const double zoom : {1e-308, 1e308}) {
    CameraSpec spec;
    spec.zoom = zoom;
    test::expect_input_error([&] { caster.camera(spec, 16, 16); }, {"zoom must be a positive number", "1e-09 to 1e+09"});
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
  test::expect_input_error([&] { RayCaster(thin, tf, RenderSettings{}); }, {"samples per ray", "limit", "--step"});
}

TEST(CrashRegressions, TinyStepIsRefusedNotRun) {
  const Volume volume = make_procedural_volume("gen:blobs:16");
  const TransferFunction tf({{0.0, glm::dvec3(1), 0.0}, {1.0, glm::dvec3(1), 1.0}});
  RenderSettings settings;
  settings.step = 1e-9;
  test::expect_input_error([&] { RayCaster(volume, tf, settings); }, {"--step 1e-09", "samples per ray"});
}

// 5. Greedy insertion with a height of -1e308: the error at a vertex overflowed to
// infinity, the vertex was "inserted" again and again.
HeightField ramp_with(double extreme) {
  HeightField dem;
  dem.allocate(9, 7, "ramp");
  dem.description = "ramp";
  for (int y = 0; y < dem.height; ++y)
    for (int x = 0; x < dem.width; ++x) {
      dem.heights[dem.index(x, y)] = x + 0.5 * y;
      dem.valid[dem.index(x, y)] = 1;
    }
  dem.heights[dem.index(4, 3)] = extreme;
  dem.heights[dem.index(0, 0)] = -extreme;
  return dem;
}

template <class F>
void finishes_within_seconds(F&& f, int seconds) {
  auto done = std::async(std::launch::async, std::forward<F>(f));
  ASSERT_EQ(done.wait_for(std::chrono::seconds(seconds)), std::future_status::ready) << "did not finish: a hang";
  done.get();
}

TEST(CrashRegressions, GreedyInsertionRefusesOverflowingHeights) {
  const HeightField dem = ramp_with(-1e308);
  finishes_within_seconds([&] {
    test::expect_input_error([&] { greedy_insertion(dem, 1.0, [](glm::ivec2, glm::ivec2, glm::ivec2) {}); },
                             {"ramp", "height 1e+308", "column 0, row 0", "out of range"});
  }, 30);
}

TEST(CrashRegressions, GreedyInsertionFinishesAtTheLargestHeights) {
  const HeightField dem = ramp_with(-kMaxAbsHeight);
  finishes_within_seconds([&] {
    Tin tin;
    std::vector<std::int64_t> ids(dem.heights.size(), -1);
    const auto stats = greedy_insertion(dem, 1.0, [&](glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
      const auto index = [&](glm::ivec2 p) {
        std::int64_t& id = ids[dem.index(p.x, p.y)];
        if (id < 0) id = std::int64_t(tin.vertices.size()), tin.vertices.push_back(p);
        return std::uint32_t(id);
      };
      tin.triangles.push_back({index(a), index(b), index(c)});
    });
    const TinCheck check = check_tin(dem, tin);
    EXPECT_TRUE(check.covers_exactly_once()) << check.first_problem;
    EXPECT_LE(stats.insertions, std::size_t(dem.width * dem.height));
  }, 30);
}

// ncols 4294967297 was read as 1 column (truncated to int).
TEST(CrashRegressions, GridSidesBeyondAnIntAreRefused) {
  test::TempDir dir;
  const std::string asc = dir.write("wide.asc", "ncols 4294967297\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n");
  test::expect_input_error([&] { read_height_field(asc); }, {"wide.asc", "ncols and nrows", "4294967297"});
}

// A directory where a file is expected asked read_file_bytes for 2^63 - 1 bytes.
TEST(CrashRegressions, DirectoriesAreRefusedAsInput) {
  test::TempDir dir;
  for (const char* name : {"x.nrrd", "x.slc", "x.mhd", "x.tet", "x.asc", "x.dem", "x.hgt", "x.tf", "x.vtk"}) {
    std::filesystem::create_directories(dir.file(name));
  }
  for (const char* volume : {"x.nrrd", "x.slc", "x.mhd", "x.vtk"}) {
    test::expect_input_error([&] { read_volume(dir.file(volume)); }, {volume, "is a directory"});
  }
  for (const char* dem : {"x.asc", "x.dem", "x.hgt"}) {
    test::expect_input_error([&] { read_height_field(dir.file(dem)); }, {dem, "is a directory"});
  }
  test::expect_input_error([&] { TransferFunction::read_file(dir.file("x.tf")); }, {"x.tf", "is a directory"});
  test::expect_input_error([&] { read_tet_mesh(dir.file("x.tet")); }, {"x.tet", "is a directory"});
  // A detached header whose data file is its own folder.
  const std::string nhdr = dir.write("v.nhdr", "NRRD0005\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: .\n");
  test::expect_input_error([&] { read_volume(nhdr); }, {"v.nhdr: data file '.'", "is a directory"});
}

}  // namespace
}  // namespace pvr
