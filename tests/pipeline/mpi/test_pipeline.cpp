// `mpirun -np P pvr render` gives the single-process image, for many rank
// counts and configurations; frames arrive in order with any token count;
// failures end the job with a message, never a hang.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "mpi_test_support.hpp"
#include "pvr/io/image_io.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

using test::run_mpi_pvr;

// Three rotations give the 6 axis views (+-Z, +-X about Y; +-Y about X) and 4 oblique ones.
const char* kRotations[] = {"--rotate 0,1,0 0,360:4", "--rotate 1,0,0 90,450:2", "--rotate 1,2,3 30,390:4"};

std::string common_args() {
  return "render " + test::shared_data("volumes/neghip.slc") + " --tf " + std::string(PVR_SOURCE_DIR) +
         "/data/tf/neghip.tf --size 96x80 --shading phong --quiet ";
}

int frames_of(const std::string& rotation) { return rotation.back() - '0'; }

void render_single(const std::string& args, const std::string& out) {
  const test::CommandResult r = test::run_command(std::string(PVR_EXECUTABLE) + " " + args + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

void expect_same_frames(const std::string& a, const std::string& b, int frames, const std::string& what) {
  for (int f = 0; f < frames; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "/f%03d.png", f);
    const ImageDifference d = compare_rgb8(read_image(a + name), read_image(b + name));
    EXPECT_LE(d.max_abs, 2.0 / 255 + 1e-9) << what << ", frame " << f;
  }
}

struct Config {
  int ranks;
  const char* clusters;
};

// Rank counts 3..12 with defaults, groups (temporal and image-space), virtualised
// compositing, the collector compositing, a caching rank, and token limits.
const Config kConfigs[] = {
    {3, ""},
    {4, ""},
    {5, "--cluster r,3 --tokens 1"},
    {6, "--cluster r,2 --group 0,1"},
    {7, "--cluster cache,1 --cluster r,3 --cluster c,1"},
    {8, "--cluster r,5 --cluster c,1 --frames-in-flight 1"},
    {9, "--cluster r,3 --group 0,0 --cluster c,1 --group 0"},
    {10, "--cluster r,2 --group 0,0,1 --cluster c,1 --group 0,1 --balance naive"},
    {11, "--cluster r,6 --cluster c,3 --tokens 3"},
    {12, "--cluster r,2 --group 0,0,1,1 --cluster c --group 0,0"},
};

// Each configuration with one of the rotations and projections in turn: every
// configuration, every view and both projections are checked (not their every
// combination, which took a minute and a half and found nothing more).
TEST(Pipeline, EqualsTheSingleProcessImageForEveryConfiguration) {
  test::TempDir dir;
  const char* projections[] = {"", "--perspective 40"};
  for (std::size_t i = 0; i < std::size(kConfigs); ++i) {
    const Config& c = kConfigs[i];
    const char* rotation = kRotations[i % std::size(kRotations)];
    const char* projection = projections[(i / std::size(kRotations)) % 2];
    const std::string args = common_args() + projection + " " + rotation;
    const std::string single = dir.file("single");
    std::filesystem::remove_all(single);
    render_single(args, single + "/f%03d.png");
    const std::string out = dir.file("mpi");
    std::filesystem::remove_all(out);
    const test::CommandResult r = run_mpi_pvr(c.ranks, args + " " + c.clusters + " --out " + out + "/f%03d.png");
    const std::string what = "np " + std::to_string(c.ranks) + " " + c.clusters + " " + projection + " " + rotation;
    ASSERT_EQ(r.exit_code, 0) << what << "\n" << r.output;
    expect_same_frames(out, single, frames_of(rotation), what);
  }
}

// The comparison: P = 3..12 renderers, both compositing strategies, both projections.
// The projections take the renderer counts in turn (orthographic the odd ones, perspective the even).
TEST(Pipeline, TreeAndBinarySwapEqualTheSingleProcessImageForThreeToTwelveRenderers) {
  test::TempDir dir;
  for (const char* projection : {"", "--perspective 40"}) {
    const std::string args = common_args() + projection + " --rotate 1,2,3 30,390:2";
    const std::string single = dir.file("single");
    std::filesystem::remove_all(single);
    render_single(args, single + "/f%03d.png");
    for (int p = *projection ? 4 : 3; p <= 12; p += 2) {
      const std::string renderers = " --cluster r," + std::to_string(p);
      const std::pair<int, std::string> runs[] = {{p + 3, renderers + " --cluster c,1 --compositing tree"},
                                                  {p + 2, renderers + " --compositing binary-swap"}};
      for (const auto& [ranks, layout] : runs) {
        const std::string out = dir.file("mpi");
        std::filesystem::remove_all(out);
        const test::CommandResult r = run_mpi_pvr(ranks, args + layout + " --out " + out + "/f%03d.png");
        const std::string what = "np " + std::to_string(ranks) + layout + " " + projection;
        ASSERT_EQ(r.exit_code, 0) << what << "\n" << r.output;
        expect_same_frames(out, single, 2, what);
      }
    }
  }
}

// Binary swap with what else a layout can hold: bands, groups, a caching rank, the default layout.
TEST(Pipeline, BinarySwapWithGroupsBandsAndACachingRank) {
  test::TempDir dir;
  const std::string args = common_args() + "--rotate 0,1,0 0,360:4 --compositing binary-swap";
  render_single(common_args() + "--rotate 0,1,0 0,360:4", dir.file("single/f%03d.png"));
  const Config configs[] = {{5, ""},
                            {6, "--cluster r,2 --group 0,1"},
                            {8, "--cluster r,3 --group 0,0"},
                            {7, "--cluster cache,1 --cluster r,4 --frames-in-flight 1"}};
  for (const Config& c : configs) {
    std::filesystem::remove_all(dir.file("mpi"));
    const test::CommandResult r = run_mpi_pvr(
        c.ranks, args + " " + c.clusters + " --out " + dir.file("mpi/f%03d.png") + " --stats " + dir.file("s.json"));
    ASSERT_EQ(r.exit_code, 0) << c.clusters << "\n" << r.output;
    expect_same_frames(dir.file("mpi"), dir.file("single"), 4, c.clusters);
    nlohmann::json stats;
    std::ifstream(dir.file("s.json")) >> stats;
    int composited = 0;
    for (const auto& rank : stats["ranks"]) {
      EXPECT_NE(rank["role"], "composite") << "binary swap needs no compositing rank";
      if (rank.contains("compositing")) composited += int(rank["compositing"]["frames"].size());
    }
    EXPECT_GT(composited, 0) << c.clusters;
  }
  const test::CommandResult refused =
      run_mpi_pvr(6, args + " --cluster r,3 --cluster c,1 --out " + dir.file("x%03d.png"), 60);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("drop the compositing clusters"), std::string::npos) << refused.output;
}

void seventy_two_frames(int tokens) {
  test::TempDir dir;
  const std::string args = common_args() + "--rotate 0,1,0 0,360:72";
  render_single(args, dir.file("single/f%03d.png"));
  const test::CommandResult r =
      run_mpi_pvr(6, args + " --cluster r,3 --cluster c,1 --tokens " + std::to_string(tokens) +
                         " --frames-in-flight 8 --out " + dir.file("mpi/f%03d.png") + " --stats " + dir.file("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_frames(dir.file("mpi"), dir.file("single"), 72, "tokens " + std::to_string(tokens));
  nlohmann::json stats;
  std::ifstream(dir.file("s.json")) >> stats;
  const auto& frames = stats["timing"]["frames"];
  ASSERT_EQ(frames.size(), 72u);
  for (std::size_t f = 1; f < frames.size(); ++f) {
    EXPECT_GE(frames[f]["done_seconds"].get<double>(), frames[f - 1]["done_seconds"].get<double>()) << "frame " << f;
  }
  EXPECT_EQ(stats["ranks"].size(), 5u);
}

TEST(Pipeline, SeventyTwoFramesWithOneToken) { seventy_two_frames(1); }
TEST(Pipeline, SeventyTwoFramesWithManyTokens) { seventy_two_frames(16); }

// --voxels u16 through the pipeline: each rendering rank samples its block's
// own 16-bit copy (over the block's range), and the frames are the single
// process's, with the copy or with the floats. (Post-classified: pre-integrated
// stretches cut at the leaves' faces differ by themselves, copy or not.)
TEST(Pipeline, SixteenBitCopiesOfAFloatVolumeGiveTheSingleProcessImage) {
  test::TempDir dir;
  const std::string args = "render gen:blobs:48 --tf " + std::string(PVR_SOURCE_DIR) +
                           "/data/tf/blobs.tf --size 96x80 --quiet --rotate 1,2,3 30,390:3 ";
  render_single(args + "--voxels u16", dir.file("copy/f%03d.png"));
  render_single(args, dir.file("floats/f%03d.png"));
  const test::CommandResult r =
      run_mpi_pvr(7, args + "--voxels u16 --cluster r,4 --cluster c,1 --out " + dir.file("mpi/f%03d.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_frames(dir.file("mpi"), dir.file("copy"), 3, "4 renderers, 16-bit copies");
  expect_same_frames(dir.file("mpi"), dir.file("floats"), 3, "4 renderers, 16-bit copies, against the floats");
}

TEST(Pipeline, StatsReportRanksAndTheModel) {
  test::TempDir dir;
  const test::CommandResult r =
      run_mpi_pvr(7, common_args() + "--rotate 0,1,0 0,360:6 --cluster r,4 --cluster c,1 --discard --out " +
                         dir.file("f%03d.png") + " --stats " + dir.file("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("f000.png")));  // discarded
  nlohmann::json stats;
  std::ifstream(dir.file("s.json")) >> stats;
  const auto& model = stats["model"];
  EXPECT_EQ(model["m_levels"], 2);
  EXPECT_GT(model["t_r_seconds"].get<double>(), 0.0);
  EXPECT_GT(model["predicted_first_frame_seconds"].get<double>(), 0.0);
  EXPECT_EQ(model["memory_per_cluster"][0]["predicted_bytes"], model["memory_per_cluster"][0]["measured_bytes"]);
  int renderers = 0;
  for (const auto& rank : stats["ranks"]) {
    if (rank["role"] == "render") {
      ++renderers;
      EXPECT_EQ(rank["frames"].size(), 6u);
      EXPECT_GT(rank["full_supervoxels"].get<int>(), 0);
    }
  }
  EXPECT_EQ(renderers, 4);
  EXPECT_GT(stats["timing"]["rle_ratio"].get<double>(), 1.5);
}

TEST(Pipeline, ReconfiguresBetweenRendersWithoutRestarting) {
  test::TempDir dir;
  const std::string tf = std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf";
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  const test::CommandResult r =
      test::run_command("timeout -k 5 120 mpirun --oversubscribe -np 7 " + std::string(RECONFIGURE_SESSION) + " " +
                        test::shared_data("volumes/neghip.slc") + " " + tf + " " + dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string base =
      "render " + test::shared_data("volumes/neghip.slc") + " --tf " + tf + " --size 96x80 --quiet ";
  render_single(base + "--rotate 0,1,0 0,360:4", dir.file("ref1/f%03d.png"));
  render_single(base + "--rotate 1,2,3 30,390:4 --perspective 30", dir.file("ref2/f%03d.png"));
  expect_same_frames(dir.file("first"), dir.file("ref1"), 4, "first configuration");
  expect_same_frames(dir.file("second"), dir.file("ref2"), 4, "second configuration");
}

TEST(Pipeline, FailuresEndTheJobWithAMessage) {
  struct Failure {
    const char* what;
    int ranks;
    std::string args;
    const char* message;
  };
  const Failure failures[] = {
      {"the master cannot read the data", 5, "/nonexistent/volume.slc",
       "pvr: /nonexistent/volume.slc: cannot open file"},
      {"the caching rank cannot", 5, "/nonexistent/volume.slc --cluster cache,1 --cluster r,2",
       "pvr: rank 1: /nonexistent/volume.slc: cannot open file"},
      {"wrong rank count", 5, "gen:blobs:16 --cluster r,4 --cluster c,2", "needs 8 ranks"},
      {"a memory cap no partition meets", 4, "gen:blobs:64 --memory-cap 0.01", "fits the memory cap"},
      {"a bad cluster (every rank sees it; rank 0 says it)", 4, "gen:blobs:16 --cluster x,3", "expected r,N"},
      {"a bad token count", 4, "gen:blobs:16 --tokens 0", "--tokens"},
  };
  const std::string rest = " --tf " + std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf --out /tmp/pvr-fail/f%03d.png";
  for (const Failure& f : failures) {
    const test::CommandResult r = run_mpi_pvr(f.ranks, "render " + f.args + rest, 60);
    EXPECT_EQ(r.exit_code, 2) << f.what << "\n" << r.output;
    EXPECT_NE(r.output.find(f.message), std::string::npos) << f.what << "\n" << r.output;
  }
}

// A rendering rank killed (SIGKILL) in the middle of an animation: the job ends
// within 10 s with a message naming the rank, and no rank is left behind.
TEST(Pipeline, AKilledRenderingRankEndsTheJobNamingIt) {
  test::TempDir dir;
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  const std::string out = dir.file("f%03d.png"), log = dir.file("log");
  const std::string job = "timeout -k 5 120 mpirun --oversubscribe -np 5 " + std::string(PVR_EXECUTABLE) +
                          " render gen:blobs:96 --tf " + PVR_SOURCE_DIR + "/data/tf/blobs.tf --size 256x256" +
                          " --rotate 0,1,0 0,360:2000 --cluster r,2 --cluster c,1 --out " + out;
  // Rank 2 is the second renderer (the layout line says "ranks 1-2"); it is found by
  // its environment once three frames are out, so the kill lands mid-animation.
  const std::string script =
      job + " > " + log +
      " 2>&1 & job=$!\n"
      "for i in $(seq 300); do [ -e " +
      dir.file("f003.png") +
      " ] && break; sleep 0.1; done\n"
      "victim=''\n"
      "for p in $(pgrep -f -- '" +
      out +
      "'); do\n"
      "  tr '\\0' '\\n' < /proc/$p/environ 2>/dev/null | grep -qx OMPI_COMM_WORLD_RANK=2 && victim=$p\n"
      "done\n"
      "[ -n \"$victim\" ] || { echo 'no rank 2 found'; kill $job; exit 9; }\n"
      "kill -9 $victim; start=$(date +%s%N)\n"
      "wait $job; rc=$?; end=$(date +%s%N)\n"
      "sleep 1\n"
      "echo \"rc=$rc ms=$(( (end - start) / 1000000 )) left=$(pgrep -f -- '" +
      out +
      "' | wc -l)\"\n"
      "cat " +
      log + "\n";
  const std::string script_path = dir.write("kill.sh", script);
  const test::CommandResult r = test::run_command("bash " + script_path);
  int rc = -1, ms = -1, left = -1;
  ASSERT_EQ(std::sscanf(r.output.c_str(), "rc=%d ms=%d left=%d", &rc, &ms, &left), 3) << r.output;
  std::printf("rank 2 killed: the job ended %d ms later (exit %d)\n", ms, rc);
  EXPECT_NE(rc, 0) << r.output;
  EXPECT_LT(ms, 10000) << "the job took " << ms << " ms to end after the kill\n" << r.output;
  EXPECT_EQ(left, 0) << "ranks left behind\n" << r.output;
  EXPECT_NE(r.output.find("render cluster 0 (group 0, band 1/1): ranks 1-2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("process rank 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("signal 9"), std::string::npos) << r.output;
}

TEST(Pipeline, MemoryCapFallsBackToAFeasiblePartition) {
  test::TempDir dir;
  // neghip (bytes, as stored) in 3 leaves: the content cuts make the largest leaf
  // 0.108 MiB, the equal-volume cuts 0.102 MiB; a cap between the two forces the fallback.
  const test::CommandResult r =
      run_mpi_pvr(6,
                  common_args() + "--rotate 0,1,0 0,360:2 --cluster r,3 --cluster c,1 --memory-cap 0.105 --out " +
                      dir.file("f%03d.png"),
                  60);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("using the equal-volume partition instead"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace pvr
