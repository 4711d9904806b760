// Camera paths and translations (`--path FILE`, `--translate DX,DY,DZ N`): the
// frame at each key equals one render with that key's camera, frames between
// keys move between them, a translation moves the view as the look-at view
// moved by the same offset would, and bad paths are one line naming the line.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "pvr/core/camera_path.hpp"
#include "pvr/io/image_io.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

using test::TempDir;

std::string tf() { return std::string(PVR_SOURCE_DIR) + "/data/tf/blobs.tf"; }
std::string series_file(const std::string& name) {
  return std::string(PVR_SOURCE_DIR) + "/tests/data/time_series/" + name;
}

test::CommandResult pvr(const std::string& args) {
  return test::run_command(std::string(PVR_EXECUTABLE) + " " + args + " 2>&1");
}

ImageDifference difference(const std::string& a, const std::string& b) {
  return compare_rgb8(read_image(a), read_image(b));
}

// Three keys: a turn about the blob and a zoom in; the middle one off the axis.
const char* kPath =
    "# time  eye  center  up  zoom\n"
    "frames 5\n"
    "0    0 0 90     0 0 0     0 1 0   1\n"
    "0.5  60 20 60   2 1 0     0 1 0   1.5\n"
    "1    90 0 0     0 0 3     0 0.8 0.6   2\n";

std::string key_camera(int k) {
  const char* cameras[] = {"--eye 0,0,90 --center 0,0,0 --up 0,1,0 --zoom 1",
                           "--eye 60,20,60 --center 2,1,0 --up 0,1,0 --zoom 1.5",
                           "--eye 90,0,0 --center 0,0,3 --up 0,0.8,0.6 --zoom 2"};
  return cameras[k];
}

void expect_keys_match(const std::string& dataset, const std::string& extra) {
  SCOPED_TRACE(dataset);
  TempDir dir;
  const std::string path = dir.write("flight.path", kPath);
  const std::string common = dataset + " --tf " + tf() + " --size 48x40 --quiet" + extra;
  const auto r = pvr("render " + common + " --path " + path + " --out " + dir.file("f%d.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int k = 0; k < 3; ++k) {
    const auto one = pvr("render " + common + " " + key_camera(k) + " --out " + dir.file("key.png"));
    ASSERT_EQ(one.exit_code, 0) << one.output;
    const ImageDifference d = difference(dir.file("f" + std::to_string(2 * k) + ".png"), dir.file("key.png"));
    EXPECT_LE(d.rms, 1.0 / 255) << "key " << k;
    EXPECT_LE(d.max_abs, 1.0 / 255) << "key " << k;
  }
  // Between keys the view moves: frame 1 is neither key 0's nor key 1's.
  EXPECT_GT(difference(dir.file("f1.png"), dir.file("f0.png")).rms, 2.0 / 255);
  EXPECT_GT(difference(dir.file("f1.png"), dir.file("f2.png")).rms, 2.0 / 255);
}

TEST(CameraPathCli, TheFrameAtEachKeyIsThatKeysCamera) {
  expect_keys_match("gen:blobs:32", "");
  expect_keys_match("gen:blobs:32", " --perspective 40");
  expect_keys_match(std::string(PVR_SOURCE_DIR) + "/tests/data/time_series/wave_0000.vtu", "");
}

TEST(CameraPathCli, InterpolationKeepsTheKeysAndTurnsSpherically) {
  CameraPath p;
  p.keys = {{0, {{0, 0, 10}, {0, 0, 0}, {0, 1, 0}}, 1}, {1, {{10, 0, 0}, {0, 0, 0}, {0, 1, 0}}, 4}};
  const CameraKey mid = p.at(0.5);
  // Halfway round a quarter turn, at the same distance, the zoom's geometric mean.
  EXPECT_NEAR(glm::length(mid.view.eye), 10.0, 1e-9);
  EXPECT_NEAR(mid.view.eye.x, 10 * std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(mid.view.eye.z, 10 * std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(mid.view.up.y, 1.0, 1e-12);
  EXPECT_NEAR(mid.zoom, 2.0, 1e-12);
  EXPECT_EQ(p.at(-3).view.eye, p.keys[0].view.eye);
  EXPECT_EQ(p.at(7).view.eye, p.keys[1].view.eye);
}

TEST(CameraPathCli, ASeriesFollowsThePathByItsStepsTimes) {
  TempDir dir;
  // Keys at the series' first and last times (0 and 1.5): its steps' frames lie on the path.
  const std::string path = dir.write("p.path",
                                     "0    0 0 90   0 0 0   0 1 0\n"
                                     "1.5  90 0 0   0 0 0   0 1 0\n");
  const auto r = pvr("render " + series_file("blob.pvd") + " --tf " + tf() + " --size 32x32 --quiet --path " + path +
                     " --out " + dir.file("f%d.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto last = pvr("render " + series_file("blob_0003.vti") + " --tf " + tf() +
                        " --size 32x32 --quiet --eye 90,0,0 --center 0,0,0 --up 0,1,0 --out " + dir.file("last.png"));
  ASSERT_EQ(last.exit_code, 0) << last.output;
  EXPECT_LE(difference(dir.file("f3.png"), dir.file("last.png")).max_abs, 1.0 / 255);
}

TEST(CameraPathCli, ATranslationMovesTheViewAsTheLookAtMovedWouldBe) {
  TempDir dir;
  const std::string common = "gen:blobs:32 --tf " + tf() + " --size 48x40 --quiet";
  const auto r =
      pvr("render " + common + " --eye 0,0,80 --center 0,0,0 --translate 12,-6,0 3 --out " + dir.file("t%d.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const char* moved[] = {"--eye 0,0,80 --center 0,0,0", "--eye 6,-3,80 --center 6,-3,0",
                         "--eye 12,-6,80 --center 12,-6,0"};
  for (int f = 0; f < 3; ++f) {
    ASSERT_EQ(pvr("render " + common + " " + moved[f] + " --out " + dir.file("m.png")).exit_code, 0);
    EXPECT_LE(difference(dir.file("t" + std::to_string(f) + ".png"), dir.file("m.png")).max_abs, 1.0 / 255) << f;
  }
  EXPECT_GT(difference(dir.file("t0.png"), dir.file("t2.png")).rms, 2.0 / 255);
  // With a rotation: each frame's turn, moved.
  const auto both = pvr("render " + common + " --rotate 0,1,0 0,90:3 --translate 5,0,0 3 --out " + dir.file("b%d.png"));
  EXPECT_EQ(both.exit_code, 0) << both.output;
}

void expect_one_line(const std::string& args, const std::vector<std::string>& fragments) {
  const auto r = pvr(args + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "not one line: " << r.output;
  for (const auto& f : fragments) EXPECT_NE(r.output.find(f), std::string::npos) << f << " in " << r.output;
}

TEST(CameraPathCli, BadPathsAreOneLineNamingTheLine) {
  TempDir dir;
  const std::string common = "render gen:blobs:16 --tf " + tf() + " --size 16x16 --out " + dir.file("f%d.png");
  expect_one_line(common + " --path " + dir.write("a.path", "0 0 0 9 0 0 0 0 1\n"), {"a.path", "line 1", "10 or 11"});
  expect_one_line(common + " --path " + dir.write("b.path", "0 0 0 9 0 0 0 0 1 0\n0 1 0 9 0 0 0 0 1 0\n"),
                  {"b.path", "line 2", "increase"});
  expect_one_line(common + " --path " + dir.write("c.path", "0 1 1 1 1 1 1 0 1 0\n"), {"c.path", "line 1", "center"});
  expect_one_line(common + " --path " + dir.write("d.path", "0 0 0 9 0 0 0 0 0 1\n"), {"d.path", "line 1", "up"});
  expect_one_line(common + " --path " + dir.write("e.path", "# nothing\n"), {"e.path", "no key"});
  expect_one_line(common + " --path " + dir.file("none.path"), {"none.path", "cannot open"});
  const std::string good = dir.write("g.path", "0 0 0 9 0 0 0 0 1 0\n1 9 0 0 0 0 0 0 1 0\n");
  expect_one_line(common + " --path " + good + " --rotate 0,1,0 0,90:4", {"--path", "--rotate"});
  expect_one_line(common + " --translate 1,0,0 3 --rotate 0,1,0 0,90:4", {"--translate", "3 frames", "4"});
  expect_one_line(common + " --translate 1,0 3", {"--translate", "DX,DY,DZ"});
}

}  // namespace
}  // namespace pvr
