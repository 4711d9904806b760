// `mpirun -np P pvr render MESH` (issue 13): sub-meshes on the rendering
// ranks, stencils exchanged, the same compositing and collector as volumes.
// For P = 3..12, every layout kind (defaults, compositing clusters with
// virtualisation, bands, groups, a caching rank) and all three compositing
// strategies, orthographic and perspective, the frames equal the
// single-process sweep; no rendering rank holds more than its own
// tetrahedra; empty sub-meshes finish their frames; bad input ends every rank.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "mpi_test_support.hpp"
#include "pvr/io/image_io.hpp"
#include "test_support.hpp"
#include "tetgen_meshes.hpp"

namespace pvr {
namespace {

using test::run_mpi_pvr;

struct Config {
  int ranks;
  const char* layout;
};

// P = 3..12; each run alternates the projection.
const Config kConfigs[] = {
    {3, ""},                                                           // one renderer, the collector composites
    {4, "--compositing binary-swap"},                                  // two renderers swapping
    {5, "--compositing scanlines"},                                    // Ma's scheme on three
    {6, ""},                                                           // three renderers, one compositor
    {7, "--cluster r,4 --cluster c,1 --tokens 1"},                     // three tree nodes on one rank
    {8, "--cluster cache,1 --cluster r,5 --compositing binary-swap"},  // a caching rank loads and scatters
    {9, "--cluster r,3 --group 0,0 --cluster c,1 --group 0"},          // two bands of the image
    {10, "--cluster r,4 --group 0,1 --compositing scanlines"},         // two groups take frames in turn
    {11, "--cluster r,6 --cluster c,3 --balance work"},
    {12, "--cluster r,10 --compositing binary-swap --balance work --frames-in-flight 1"},
};

void expect_same_frames(const std::string& a, const std::string& b, int frames, const std::string& what) {
  for (int f = 0; f < frames; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "/f%03d.png", f);
    const ImageDifference d = compare_rgb8(read_image(a + name), read_image(b + name));
    EXPECT_LE(d.rms, 1.0 / 255) << what << ", frame " << f;
    EXPECT_LE(d.max_abs, 4.0 / 255 + 1e-9) << what << ", frame " << f;
  }
}

std::size_t total_tetrahedra(const std::string& stats_path) {
  nlohmann::json stats;
  std::ifstream(stats_path) >> stats;
  return stats["mesh"]["tetrahedra"].get<std::size_t>();
}

// The configurations `which` selects (every one, or every other from `first`)
// against the single-process sweep, orthographic and perspective in turn; the
// stats show each rendering rank holding only its own tetrahedra.
struct Selection {
  std::size_t first = 0, step = 1;
  int phase = 0;  // the first run's projection (0: orthographic)
};

void expect_pipeline_matches(const test::TempDir& dir, const std::string& dataset, const std::string& tf,
                             const std::string& size, Selection which = {}) {
  const std::string base =
      "render " + dataset + " --tf '" + tf + "' --size " + size + " --quiet --rotate 1,2,3 30,210:2 ";
  const char* projections[] = {"", "--perspective 40"};
  for (int p = 0; p < 2; ++p) {
    const test::CommandResult r = test::run_command(std::string(PVR_EXECUTABLE) + " " + base + projections[p] +
                                                    " --out " + dir.file("single" + std::to_string(p) + "/f%03d.png") +
                                                    " --stats " + dir.file("single.json") + " 2>&1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::size_t tets = total_tetrahedra(dir.file("single.json"));
  for (std::size_t i = which.first, run = 0; i < std::size(kConfigs); i += which.step, ++run) {
    const Config& c = kConfigs[i];
    const int p = int((run + std::size_t(which.phase)) % 2);
    const std::string out = dir.file("mpi");
    std::filesystem::remove_all(out);
    const std::string what = dataset + ", np " + std::to_string(c.ranks) + " " + c.layout + " " + projections[p];
    const test::CommandResult r = run_mpi_pvr(c.ranks, base + projections[p] + " " + c.layout + " --out " + out +
                                                           "/f%03d.png --stats " + dir.file("mpi.json") + " 2>&1");
    ASSERT_EQ(r.exit_code, 0) << what << "\n" << r.output;
    expect_same_frames(out, dir.file("single" + std::to_string(p)), 2, what);
    nlohmann::json stats;
    std::ifstream(dir.file("mpi.json")) >> stats;
    std::size_t held = 0, renderers = 0, most = 0;
    for (const auto& rank : stats["ranks"]) {
      if (rank["role"] != "render") continue;
      ++renderers;
      const std::size_t own = rank["leaf_content"]["tetrahedra"].get<std::size_t>();
      held += own;
      most = std::max(most, own);
    }
    // Each cluster holds the mesh once, split among its ranks.
    const std::size_t clusters = stats["model"]["memory_per_cluster"].size();
    EXPECT_EQ(held, tets * clusters) << what;
    if (renderers > clusters) {
      EXPECT_LT(most, tets) << what << ": no rendering rank holds the whole mesh";
    }
  }
}

const char* kFinTf = "{0.2 0 0 1 0} {0.6 0.2 0.9 0.3 0.2} {1.2 1 1 0 0.5} {3 1 0 0 0.9}";

TEST(MeshPipeline, BluntFin) {
  const std::string fin =
      test::shared_data("plot3d/bluntfinxyz.bin") + " --q " + test::shared_data("plot3d/bluntfinq.bin") + " --stride 2";
  expect_pipeline_matches(test::TempDir(), fin, kFinTf, "80x60");
}

TEST(MeshPipeline, Combustor) {
  const std::string comb =
      test::shared_data("plot3d/combxyz.bin") + " --q " + test::shared_data("plot3d/combq.bin") + " --stride 2";
  expect_pipeline_matches(test::TempDir(), comb, "{0.2 0.1 0.2 0.9 0.05} {0.45 0.9 0.8 0.1 0.6} {0.71 1 0.1 0.1 0.2}",
                          "80x60", {1, 2, 0});
}

TEST(MeshPipeline, VtkTetraMesh) {
  expect_pipeline_matches(test::TempDir(), test::shared_data("tets/tetraMesh.vtk"),
                          "{0 0.1 0.2 0.9 0.02} {0.5 0.9 0.8 0.1 0.3} {1 1 0.1 0.1 0.05}", "64x48", {0, 2, 1});
}

// TetGen meshes made here: the scalar's range from the mesh read back. Like
// the combustor and tetraMesh.vtk, each takes every other configuration (the
// four TetGen meshes cover each one in both projections; the Blunt Fin takes
// them all), to keep the suite's time.
void expect_tetgen_pipeline_matches(TetMesh (*make)(const test::TempDir&), const std::string& name, Selection which) {
  test::TempDir dir;
  const TetMesh mesh = make(dir);
  const double lo = mesh.scalar_min, hi = mesh.scalar_max, mid = 0.5 * (lo + hi);
  const std::string tf = "{" + std::to_string(lo) + " 0.1 0.2 0.9 0.05} {" + std::to_string(mid) +
                         " 0.9 0.8 0.1 0.4} {" + std::to_string(hi) + " 1 0.1 0.1 0.1}";
  expect_pipeline_matches(dir, dir.path() + "/" + name + ".1.node", tf, "56x48", which);
}

TEST(MeshPipeline, TetGenTorus) { expect_tetgen_pipeline_matches(test::torus, "torus", {0, 2, 0}); }
TEST(MeshPipeline, TetGenCubeWithCavity) {
  expect_tetgen_pipeline_matches(test::cube_with_cavity, "cavity", {1, 2, 0});
}
TEST(MeshPipeline, TetGenTwoDisjointSpheres) {
  expect_tetgen_pipeline_matches(test::two_spheres, "spheres", {1, 2, 1});
}
TEST(MeshPipeline, TetGenCellsSpanning1To100000) {
  expect_tetgen_pipeline_matches(test::graded_cube, "graded", {0, 2, 1});
}

// One tetrahedron on five renderers (four sub-meshes empty), and a zoomed view
// that leaves regions unseen: every frame still completes.
TEST(MeshPipeline, EmptySubMeshesAndUnseenRegionsCompleteEveryFrame) {
  test::TempDir dir;
  const std::string one = dir.write("one.tet", "TET\n4 1\n0 0 0 0\n1 0 0 0.3\n0 1 0 0.6\n0 0 1 1\n0 1 2 3\n");
  const std::string tf = " --tf '{0 0.1 0.2 0.9 0.3} {1 1 0.1 0.1 0.6}' --size 32x32 --quiet --rotate 1,1,0 0,90:3 ";
  for (const char* layout : {"--cluster r,5 --cluster c,1", "--cluster r,5 --compositing binary-swap",
                             "--cluster r,5 --compositing scanlines"}) {
    std::filesystem::remove_all(dir.file("mpi"));
    const test::CommandResult r = run_mpi_pvr(8 - (std::string(layout).find("c,1") == std::string::npos),
                                              "render " + one + tf + layout + " --out " + dir.file("mpi/f%03d.png") +
                                                  " --stats " + dir.file("s.json") + " 2>&1",
                                              60);
    ASSERT_EQ(r.exit_code, 0) << layout << "\n" << r.output;
    ASSERT_EQ(test::run_command(std::string(PVR_EXECUTABLE) + " render " + one + tf + " --out " +
                                dir.file("single/f%03d.png"))
                  .exit_code,
              0);
    expect_same_frames(dir.file("mpi"), dir.file("single"), 3, layout);
    nlohmann::json stats;
    std::ifstream(dir.file("s.json")) >> stats;
    int empty = 0;
    for (const auto& rank : stats["ranks"])
      if (rank["role"] == "render") empty += rank["leaf_content"]["tetrahedra"] == 0;
    EXPECT_EQ(empty, 4) << layout;
  }
  const std::string fin =
      test::shared_data("plot3d/bluntfinxyz.bin") + " --q " + test::shared_data("plot3d/bluntfinq.bin") + " --stride 4";
  const std::string zoomed =
      "render " + fin + " --tf '" + kFinTf + "' --size 48x40 --quiet --zoom 6 --rotate 0,1,0 0,180:3 ";
  ASSERT_EQ(
      test::run_command(std::string(PVR_EXECUTABLE) + " " + zoomed + "--out " + dir.file("zs/f%03d.png")).exit_code, 0);
  const test::CommandResult r =
      run_mpi_pvr(10, zoomed + "--cluster r,8 --out " + dir.file("zm/f%03d.png") + " 2>&1", 60);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_frames(dir.file("zm"), dir.file("zs"), 3, "zoomed in");
}

// Bad input under mpirun: one clear message, exit code 2, never a hang.
TEST(MeshPipeline, BadInputEndsEveryRankWithOneMessage) {
  test::TempDir dir;
  const std::string tf = " --tf '{0 1 1 1 0.5} {1 1 1 1 0.5}' --quiet --out " + dir.file("x.png");
  const std::string broken = dir.write("bad.tet", "TET\n4 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 1 2 4\n");
  const std::string cut = dir.write("cut.tet", "TET\n4 1\n0 0 0 0\n1 0 0 0\n");
  const std::pair<std::string, std::vector<std::string>> cases[] = {
      {"render " + dir.file("missing.tet") + tf, {"missing.tet"}},
      {"render " + broken + tf, {"bad.tet", "line 7", "index 3 of tetrahedron 0"}},
      {"render " + cut + tf, {"cut.tet", "ends"}},
      {"render " + broken + tf + " --reference", {"--reference", "one process"}},
      {"render " + test::shared_data("tets/tetraMesh.vtk") + tf + " --perspective 40 --eye 0,0,0 --center 0,0,-1",
       {"eye plane"}},
  };
  for (const auto& [args, fragments] : cases) {
    const test::CommandResult r = run_mpi_pvr(6, args + " 2>&1", 60);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    for (const std::string& f : fragments) EXPECT_NE(r.output.find(f), std::string::npos) << f << " in\n" << r.output;
  }
  const test::CommandResult volume =
      run_mpi_pvr(4,
                  "render gen:blobs:16 --tf " + std::string(PVR_SOURCE_DIR) +
                      "/data/tf/blobs.tf --compositing scanlines --quiet --out " + dir.file("v.png") + " 2>&1",
                  60);
  EXPECT_EQ(volume.exit_code, 2) << volume.output;
  EXPECT_NE(volume.output.find("meshes only"), std::string::npos) << volume.output;
}

}  // namespace
}  // namespace pvr
