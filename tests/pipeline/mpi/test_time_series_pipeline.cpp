// Time series through the MPI pipeline: every step's frame equals the one
// process's (RMS 1/255) with no caching rank, cache,1 and cache,2, under tree
// and binary-swap compositing; a fixed mesh is partitioned once and a changed
// one again; a bad step ends every rank with one line naming it.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "mpi_test_support.hpp"
#include "pvr/io/image_io.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

using test::TempDir;

std::string series_file(const std::string& name) {
  return std::string(PVR_SOURCE_DIR) + "/tests/data/time_series/" + name;
}
std::string tf() { return std::string(PVR_SOURCE_DIR) + "/data/tf/blobs.tf"; }

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string frame(const TempDir& dir, const std::string& prefix, int f) {
  return dir.file(prefix + std::to_string(f) + ".png");
}

struct Layout {
  int ranks;
  std::string clusters;
};

// The series rendered in one process, then under each layout: frame by frame the same.
nlohmann::json expect_pipeline_matches(const std::string& series, int steps, const std::vector<Layout>& layouts,
                                       const std::string& extra = "") {
  TempDir dir;
  const std::string common =
      series_file(series) + " --tf " + tf() + " --size 48x40 --quiet --rotate 0,1,0 0,120:1" + extra;
  const auto one = test::run_command(std::string(PVR_EXECUTABLE) + " render " + common + " --out " +
                                     dir.file("one%d.png") + " 2>&1");
  EXPECT_EQ(one.exit_code, 0) << one.output;
  nlohmann::json last;
  for (const Layout& l : layouts) {
    SCOPED_TRACE(series + " " + std::to_string(l.ranks) + " ranks " + l.clusters);
    const auto r = test::run_mpi_pvr(l.ranks, "render " + common + " " + l.clusters + " --out " +
                                                  dir.file("mpi%d.png") + " --stats " + dir.file("s.json"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    if (r.exit_code != 0) continue;
    for (int f = 0; f < steps; ++f) {
      const ImageDifference d = compare_rgb8(read_image(frame(dir, "one", f)), read_image(frame(dir, "mpi", f)));
      EXPECT_LE(d.rms, 1.0 / 255) << "frame " << f;
    }
    last = read_json(dir.file("s.json"));
    EXPECT_EQ(last["timing"]["frames"].size(), std::size_t(steps));
  }
  return last;
}

TEST(TimeSeriesPipeline, VolumeStepsMatchOneProcessWithAndWithoutCachingRanks) {
  const std::vector<Layout> layouts = {{5, ""},
                                       {6, "--cluster cache,1 --cluster r,2 --cluster c"},
                                       {7, "--cluster cache,2 --cluster r,2 --cluster c"},
                                       {8, "--cluster cache,2 --cluster r,4 --compositing binary-swap"}};
  expect_pipeline_matches("blob.pvd", 4, layouts);
  expect_pipeline_matches("blob_parts.pvd", 4, {layouts[2]});
  expect_pipeline_matches("../xdmf/blob.xdmf", 4, {layouts[2]});
}

TEST(TimeSeriesPipeline, AFixedMeshIsPartitionedOnceAndAChangedOneAgain) {
  const std::vector<Layout> layouts = {{5, ""}, {8, "--cluster cache,2 --cluster r,3 --cluster c,1"}};
  const nlohmann::json fixed = expect_pipeline_matches("wave.pvd", 4, layouts);
  EXPECT_EQ(fixed["series"]["partitions"], 1);
  const nlohmann::json changed = expect_pipeline_matches("remesh.pvd", 3, layouts);
  EXPECT_EQ(changed["series"]["partitions"], 3);
  expect_pipeline_matches("wave.pvd", 4, {{7, "--cluster cache,1 --cluster r,4"}}, " --compositing binary-swap");
  EXPECT_EQ(expect_pipeline_matches("../xdmf/wave.xdmf", 4, {layouts[1]})["series"]["partitions"], 1);
}

TEST(TimeSeriesPipeline, CameraPathsAndTranslationsMatchOneProcess) {
  TempDir dir;
  const std::string path = dir.write("p.path",
                                     "frames 4\n0 0 0 90 0 0 0 0 1 0 1\n1 60 20 60 2 1 0 0 1 0 1.5\n"
                                     "2 90 0 0 0 0 3 0 0.8 0.6 2\n");
  for (const std::string& camera :
       std::vector<std::string>{" --path " + path, " --rotate 0,1,0 0,60:3 --translate 6,-3,0 3"}) {
    SCOPED_TRACE(camera);
    const std::string common = "gen:blobs:32 --tf " + tf() + " --size 40x40 --quiet" + camera;
    const auto one = test::run_command(std::string(PVR_EXECUTABLE) + " render " + common + " --out " +
                                       dir.file("one%d.png") + " 2>&1");
    ASSERT_EQ(one.exit_code, 0) << one.output;
    const auto r = test::run_mpi_pvr(5, "render " + common + " --out " + dir.file("mpi%d.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (int f = 0; f < 3; ++f) {
      const ImageDifference d = compare_rgb8(read_image(frame(dir, "one", f)), read_image(frame(dir, "mpi", f)));
      EXPECT_LE(d.rms, 1.0 / 255) << "frame " << f;
    }
  }
}

TEST(TimeSeriesPipeline, ABadStepEndsEveryRankWithOneLine) {
  TempDir dir;
  std::filesystem::copy(series_file("blob_0000.vti"), dir.file("d_0.vti"));
  std::filesystem::copy(series_file("blob_0001.vti"), dir.file("d_1.vti"));
  dir.write("d_2.vti", "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\">");  // cut short
  for (const std::string clusters : {"", "--cluster cache,2 --cluster r,2 --cluster c"}) {
    SCOPED_TRACE(clusters);
    const auto r = test::run_mpi_pvr(clusters.empty() ? 5 : 7,
                                     "render " + dir.file("d_%d.vti") + " --tf " + tf() + " --size 16x16 --quiet " +
                                         clusters + " --out " + dir.file("f%d.png"),
                                     60);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("d_2.vti"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace pvr
