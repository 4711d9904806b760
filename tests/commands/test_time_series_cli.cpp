// `pvr render SERIES` in one process: one frame a step, each equal to rendering
// that step's file alone; the mesh series keep or change their topology as
// --stats says; bad series are one line naming the file.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "pvr/core/number_parsing.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/time_series.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

using test::TempDir;

std::string series_file(const std::string& name) {
  return std::string(PVR_SOURCE_DIR) + "/tests/data/time_series/" + name;
}
std::string tf() { return std::string(PVR_SOURCE_DIR) + "/data/tf/blobs.tf"; }

test::CommandResult pvr(const std::string& args) {
  return test::run_command(std::string(PVR_EXECUTABLE) + " " + args + " 2>&1");
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The frames of `series` rendered at once equal each step's file rendered alone at the frame's angle.
void expect_frames_equal_steps(const std::string& series, const std::string& extra) {
  SCOPED_TRACE(series);
  TempDir dir;
  const std::string common = " --tf " + tf() + " --size 48x40 --quiet" + extra;
  const auto all = pvr("render " + series_file(series) + common + " --rotate 0,1,0 0,120:1 --out " +
                       dir.file("f%02d.png") + " --stats " + dir.file("s.json"));
  ASSERT_EQ(all.exit_code, 0) << all.output;
  const nlohmann::json stats = read_json(dir.file("s.json"));
  const auto& frames = stats["frames"];
  const TimeSeries s = read_time_series(series_file(series));
  ASSERT_EQ(frames.size(), s.steps.size());
  for (std::size_t f = 0; f < frames.size(); ++f) {
    EXPECT_EQ(frames[f]["step"], f);
    EXPECT_DOUBLE_EQ(frames[f]["time"].get<double>(), s.steps[f].time);
    const std::string angle = format_real(120.0 * double(f) / double(frames.size()));
    // A step in parts is rendered alone from its parts' own collection, one step long.
    std::string alone = s.steps[f].files[0];
    if (s.steps[f].files.size() > 1) alone = series_file(series) + " --time " + std::to_string(f);
    const auto one =
        pvr("render " + alone + common + " --rotate 0,1,0 " + angle + "," + angle + ":1 --out " + dir.file("one.png"));
    ASSERT_EQ(one.exit_code, 0) << one.output;
    char name[16];
    std::snprintf(name, sizeof name, "f%02zu.png", f);
    const ImageDifference d = compare_rgb8(read_image(dir.file(name)), read_image(dir.file("one.png")));
    EXPECT_LE(d.rms, 1.0 / 255) << "frame " << f;
    EXPECT_EQ(d.max_abs, 0) << "one process, frame " << f;  // the same caster on the same data
  }
}

TEST(TimeSeriesCli, EveryFrameIsItsStepRenderedAlone) {
  expect_frames_equal_steps("blob.pvd", "");
  expect_frames_equal_steps("wave.pvd", "");
  expect_frames_equal_steps("remesh.pvd", "");
}

TEST(TimeSeriesCli, XdmfSeriesRenderAsTheVtkSeriesTheyHold) {
  TempDir dir;
  const std::string common = " --tf " + tf() + " --size 32x32 --quiet --rotate 0,1,0 0,120:1";
  const std::string x = std::string(PVR_SOURCE_DIR) + "/tests/data/xdmf/";
  for (const auto& [vtk, xdmf] : {std::pair{"blob.pvd", "blob.xdmf"}, std::pair{"wave.pvd", "wave.xdmf"}}) {
    SCOPED_TRACE(xdmf);
    ASSERT_EQ(pvr("render " + series_file(vtk) + common + " --out " + dir.file("v%d.png")).exit_code, 0);
    const auto r =
        pvr("render " + x + xdmf + common + " --out " + dir.file("x%d.png") + " --stats " + dir.file("s.json"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (int f = 0; f < 4; ++f) {
      const ImageDifference d = compare_rgb8(read_image(dir.file("v" + std::to_string(f) + ".png")),
                                             read_image(dir.file("x" + std::to_string(f) + ".png")));
      EXPECT_LE(d.rms, 1.0 / 255) << "frame " << f;
    }
    EXPECT_EQ(read_json(dir.file("s.json"))["series"]["how"], "XDMF temporal collection");
  }
  ASSERT_EQ(
      pvr("render " + x + "mixed.vtu --tf " + tf() + " --size 32x32 --quiet --out " + dir.file("mv.png")).exit_code, 0);
  ASSERT_EQ(
      pvr("render " + x + "mixed.xdmf --tf " + tf() + " --size 32x32 --quiet --out " + dir.file("mx.png")).exit_code,
      0);
  EXPECT_LE(compare_rgb8(read_image(dir.file("mv.png")), read_image(dir.file("mx.png"))).rms, 1.0 / 255);
  const auto bad = pvr("render " + x + "bad_size.xdmf --tf " + tf() + " --quiet --out " + dir.file("b.png"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("mixed.h5:/short"), std::string::npos) << bad.output;
}

TEST(TimeSeriesCli, EveryNameOfASeriesGivesItsFrames) {
  TempDir dir;
  const std::string common = " --tf " + tf() + " --size 32x32 --quiet --rotate 0,1,0 0,120:1";
  ASSERT_EQ(pvr("render " + series_file("blob.pvd") + common + " --out " + dir.file("pvd%d.png")).exit_code, 0);
  for (const std::string name : {"blob.series", "blob_%04d.vti", "blob_[0-9]*.vti"}) {
    SCOPED_TRACE(name);
    const auto r = pvr("render '" + series_file(name) + "'" + common + " --out " + dir.file("f%d.png"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (int f = 0; f < 4; ++f) {
      const ImageDifference d = compare_rgb8(read_image(dir.file("pvd" + std::to_string(f) + ".png")),
                                             read_image(dir.file("f" + std::to_string(f) + ".png")));
      EXPECT_EQ(d.max_abs, 0) << "frame " << f;
    }
  }
}

TEST(TimeSeriesCli, AStepInPartsRendersAsTheWholeStep) {
  TempDir dir;
  for (const auto& [whole, parts] :
       {std::pair{"blob.pvd", "blob_parts.pvd"}, std::pair{"wave.pvd", "wave_parts.pvd"}}) {
    const std::string common = " --tf " + tf() + " --size 48x40 --quiet --rotate 0,1,0 0,90:1";
    ASSERT_EQ(pvr("render " + series_file(whole) + common + " --out " + dir.file("w%d.png")).exit_code, 0);
    ASSERT_EQ(pvr("render " + series_file(parts) + common + " --out " + dir.file("p%d.png")).exit_code, 0);
    for (int f = 0; f < 4; ++f) {
      const ImageDifference d = compare_rgb8(read_image(dir.file("w" + std::to_string(f) + ".png")),
                                             read_image(dir.file("p" + std::to_string(f) + ".png")));
      EXPECT_LE(d.rms, 1.0 / 255) << parts << " frame " << f;
    }
  }
}

TEST(TimeSeriesCli, AFixedMeshKeepsItsTopologyAndAChangedOneIsReread) {
  TempDir dir;
  for (const auto& [series, changes] : {std::pair{"wave.pvd", 0}, std::pair{"remesh.pvd", 2}}) {
    const auto r = pvr("render " + series_file(series) + " --tf " + tf() + " --size 24x24 --quiet --out " +
                       dir.file("f%d.png") + " --stats " + dir.file("s.json"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json stats = read_json(dir.file("s.json"));
    EXPECT_EQ(stats["series"]["topology_changes"], changes) << series;
    EXPECT_EQ(stats["series"]["steps_read"], stats["frames"].size()) << series;
  }
}

TEST(TimeSeriesCli, TimeSelectionsPickTheirSteps) {
  TempDir dir;
  const std::string common = series_file("blob.pvd") + " --tf " + tf() + " --size 16x16 --quiet --out " +
                             dir.file("f%d.png") + " --stats " + dir.file("s.json");
  ASSERT_EQ(pvr("render " + common + " --time 1:3:2").exit_code, 0);
  nlohmann::json frames = read_json(dir.file("s.json"))["frames"];
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0]["step"], 1);
  EXPECT_EQ(frames[1]["step"], 3);
  ASSERT_EQ(pvr("render " + common + " --time-values 0.2:1.4:3").exit_code, 0);
  frames = read_json(dir.file("s.json"))["frames"];
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[1]["step"], 2);
}

TEST(TimeSeriesCli, InfoPrintsWhatADatasetHolds) {
  const auto series = pvr("info " + series_file("blob.pvd") + " --json");
  ASSERT_EQ(series.exit_code, 0) << series.output;
  const nlohmann::json s = nlohmann::json::parse(series.output);
  EXPECT_EQ(s["kind"], "volume");
  EXPECT_EQ(s["format"], "VTK XML image");
  EXPECT_EQ(s["dims"], nlohmann::json({16, 14, 12}));
  ASSERT_EQ(s["steps"].size(), 4u);
  EXPECT_DOUBLE_EQ(s["steps"][3]["time"].get<double>(), 1.5);
  ASSERT_EQ(s["arrays"].size(), 1u);
  EXPECT_EQ(s["arrays"][0]["name"], "density");
  EXPECT_NEAR(s["arrays"][0]["range"][1].get<double>(), s["range"][1].get<double>(), 1e-6);
  const auto mesh = pvr("info " + series_file("wave_0000.vtu") + " --json");
  ASSERT_EQ(mesh.exit_code, 0) << mesh.output;
  const nlohmann::json m = nlohmann::json::parse(mesh.output);
  EXPECT_EQ(m["kind"], "mesh");
  EXPECT_EQ(m["tetrahedra"], 2560);
  EXPECT_EQ(m["components"], 1);
  const auto text = pvr("info " + series_file("wave_parts.pvd"));
  ASSERT_EQ(text.exit_code, 0) << text.output;
  for (const char* f : {"mesh", "4 time steps", "step 3", "+1 parts"})
    EXPECT_NE(text.output.find(f), std::string::npos) << f << " in " << text.output;
  const auto x = pvr("info " + std::string(PVR_SOURCE_DIR) + "/tests/data/xdmf/wave.xdmf --json");
  ASSERT_EQ(x.exit_code, 0) << x.output;
  const nlohmann::json xi = nlohmann::json::parse(x.output);
  EXPECT_EQ(xi["kind"], "mesh");
  EXPECT_EQ(xi["series"], "XDMF temporal collection");
  ASSERT_EQ(xi["arrays"].size(), 1u);
  EXPECT_EQ(xi["arrays"][0]["name"], "field");
  EXPECT_TRUE(xi["arrays"][0].contains("range"));
  const auto bad = pvr("info " + series_file("nothing_%02d.vti"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

void expect_one_line(const std::string& args, const std::vector<std::string>& fragments) {
  const auto r = pvr(args + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "not one line: " << r.output;
  for (const auto& f : fragments) EXPECT_NE(r.output.find(f), std::string::npos) << f << " in " << r.output;
}

TEST(TimeSeriesCli, BadSeriesAreOneLineNamingTheFileAndTheStep) {
  TempDir dir;
  const std::string out = " --tf " + tf() + " --size 16x16 --out " + dir.file("f%d.png");
  expect_one_line("render " + dir.file("none_%03d.vti") + out, {"none_%03d.vti", "matches no file"});
  expect_one_line("render " + series_file("blob.pvd") + out + " --time 2:7", {"blob.pvd", "step 7", "4 steps"});
  expect_one_line("render " + series_file("blob.pvd") + out + " --time-values 1:9:2", {"blob.pvd", "outside"});
  expect_one_line("render " + series_file("blob.pvd") + out + " --time 0:1 --time-values 0:1:2",
                  {"--time", "--time-values", "one of"});
  std::filesystem::copy(series_file("blob_0000.vti"), dir.file("d_0.vti"));
  std::filesystem::copy(series_file("blob_parts_0001_0.vti"), dir.file("d_1.vti"));  // half the z extent
  expect_one_line("render " + dir.file("d_%d.vti") + out, {"d_1.vti", "step 1", "same dims"});
  std::filesystem::copy(series_file("blob_0002.vti"), dir.file("a_0.vti"));
  dir.write("a.pvd",
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n"
            "<DataSet timestep=\"0\" file=\"a_0.vti\"/>\n</Collection>\n</VTKFile>\n");
  expect_one_line("render " + dir.file("a.pvd") + out + " --array pressure", {"a_0.vti", "pressure"});
  std::filesystem::copy(series_file("wave_0000.vtu"), dir.file("m_0.vtu"));
  std::filesystem::copy(series_file("blob_0001.vti"), dir.file("m_1.vtu"));
  expect_one_line("render " + dir.file("m_%d.vtu") + out, {"m_1.vtu"});
}

}  // namespace
}  // namespace pvr
