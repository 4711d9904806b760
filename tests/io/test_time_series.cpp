// Time series named as one dataset: patterns, globs, ParaView's .pvd and VTK's
// .series (the files in tests/data/time_series, written with VTK's writers), the
// step selections, a step in parts, and every bad series refused with its file.
#include <gtest/gtest.h>

#include <filesystem>

#include "pvr/core/time_selection.hpp"
#include "pvr/io/series_plan.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/irregular/mesh/mesh_source.hpp"
#include "test_support.hpp"
#include "vtk_xml_writer.hpp"

namespace pvr {
namespace {

using test::TempDir;

std::string series_file(const std::string& name) {
  return std::string(PVR_SOURCE_DIR) + "/tests/data/time_series/" + name;
}

std::string name_of(const std::string& path) { return std::filesystem::path(path).filename().string(); }

Volume small_volume(int nx, float offset) {
  Volume v;
  v.dims = {nx, 4, 3};
  v.values.resize(v.voxel_count());
  for (std::size_t i = 0; i < v.values.size(); ++i) v.values[i] = float(i) + offset;
  v.update_range();
  return v;
}

TEST(TimeSeries, NamesThatAreSeries) {
  EXPECT_TRUE(is_time_series("run/step_%04d.vti"));
  EXPECT_TRUE(is_time_series("run/step_*.vti"));
  EXPECT_TRUE(is_time_series("a.pvd"));
  EXPECT_TRUE(is_time_series("a.vti.series"));
  EXPECT_FALSE(is_time_series("a.vti"));
  EXPECT_FALSE(is_time_series("gen:blobs:64"));
  EXPECT_FALSE(is_time_series("100%%.vti"));
}

TEST(TimeSeries, ParaViewCollectionGivesStepsInTimeOrderWithTheirParts) {
  const TimeSeries whole = read_time_series(series_file("blob.pvd"));
  ASSERT_EQ(whole.steps.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(whole.steps[i].time, 0.5 * double(i));
    ASSERT_EQ(whole.steps[i].files.size(), 1u);
    EXPECT_EQ(name_of(whole.steps[i].files[0]), "blob_000" + std::to_string(i) + ".vti");
  }
  const TimeSeries parts = read_time_series(series_file("blob_parts.pvd"));
  ASSERT_EQ(parts.steps.size(), 4u);
  EXPECT_EQ(parts.steps[2].files.size(), 2u);
  EXPECT_EQ(name_of(parts.steps[2].files[1]), "blob_parts_0002_1.vti");
  const TimeSeries json = read_time_series(series_file("blob.series"));
  ASSERT_EQ(json.steps.size(), 4u);
  EXPECT_DOUBLE_EQ(json.steps[3].time, 1.5);
  EXPECT_EQ(json.steps[3].files, whole.steps[3].files);
}

TEST(TimeSeries, PatternsAndGlobsGoInNumericOrder) {
  TempDir dir;
  for (int n : {10, 2, 0, 8, 4, 6})
    test::write_vti(dir.file("s_" + std::to_string(n) + ".vti"), small_volume(3, 0), {});
  dir.write("s_x.vti", "not a step");
  const TimeSeries glob = read_time_series(dir.file("s_[0-9]*.vti"));
  ASSERT_EQ(glob.steps.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(glob.steps[i].time, 2.0 * double(i));
  const TimeSeries pattern = read_time_series(dir.file("s_%d.vti"));
  ASSERT_EQ(pattern.steps.size(), 6u);
  EXPECT_EQ(name_of(pattern.steps[5].files[0]), "s_10.vti");
  const TimeSeries padded = read_time_series(series_file("blob_%04d.vti"));
  EXPECT_EQ(padded.steps.size(), 4u);
}

TEST(TimeSeries, BadSeriesNameTheirFile) {
  TempDir dir;
  for (int n : {0, 1, 3}) test::write_vti(dir.file("g_" + std::to_string(n) + ".vti"), small_volume(3, 0), {});
  test::expect_input_error([&] { read_time_series(dir.file("g_%d.vti")); }, {"g_2.vti", "missing"});
  test::expect_input_error([&] { read_time_series(dir.file("none_%03d.vti")); }, {"none_%03d.vti", "matches no file"});
  test::expect_input_error([&] { read_time_series(dir.file("none_*.vti")); }, {"matches no file"});
  const std::string head = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  dir.write("missing.pvd",
            head +
                "<DataSet timestep=\"0\" file=\"g_0.vti\"/>\n<DataSet timestep=\"1\" file=\"gone.vti\"/>\n"
                "</Collection>\n</VTKFile>\n");
  test::expect_input_error([&] { read_time_series(dir.file("missing.pvd")); }, {"missing.pvd", "gone.vti", "missing"});
  dir.write("twice.pvd", head +
                             "<DataSet timestep=\"0\" part=\"0\" file=\"g_0.vti\"/>\n"
                             "<DataSet timestep=\"0\" part=\"0\" file=\"g_1.vti\"/>\n</Collection>\n</VTKFile>\n");
  test::expect_input_error([&] { read_time_series(dir.file("twice.pvd")); }, {"twice.pvd", "part 0 twice"});
  dir.write("cut.pvd", head + "<DataSet timestep=\"0\" file=\"g_0.vti\"");
  test::expect_input_error([&] { read_time_series(dir.file("cut.pvd")); }, {"cut.pvd", "offset"});
  dir.write("empty.pvd", head + "</Collection>\n</VTKFile>\n");
  test::expect_input_error([&] { read_time_series(dir.file("empty.pvd")); }, {"empty.pvd", "no <DataSet>"});
  dir.write("back.series", R"({"files": [{"name": "g_0.vti", "time": 1}, {"name": "g_1.vti", "time": 1}]})");
  test::expect_input_error([&] { read_time_series(dir.file("back.series")); }, {"back.series", "files[1]", "increase"});
  dir.write("bad.series", R"({"files": [{"name": "g_0.vti", "time": 0},)");
  test::expect_input_error([&] { read_time_series(dir.file("bad.series")); }, {"bad.series", "offset"});
}

TEST(TimeSeries, SelectionsPickStepsByIndexOrNearestTime) {
  const std::vector<double> times = {0.0, 0.5, 1.0, 1.5, 2.0};
  EXPECT_EQ(TimeSelection{}.select(times, "s"), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(parse_time_indices("1:4:2", "--time").select(times, "s"), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(parse_time_indices("3", "--time").select(times, "s"), (std::vector<std::size_t>{3}));
  EXPECT_EQ(parse_time_values("0.2:1.8:3", "--time-values").select(times, "s"), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(parse_time_values("0.25:0.25:1", "--time-values").select(times, "s"), (std::vector<std::size_t>{0}));
  test::expect_input_error([&] { parse_time_indices("2:5", "--time").select(times, "series.pvd"); },
                           {"series.pvd", "step 5", "5 steps"});
  test::expect_input_error([&] { parse_time_values("0:2.5:3", "--time-values").select(times, "series.pvd"); },
                           {"series.pvd", "outside", "0 to 2"});
  for (const char* bad : {"", "a", "3:1", "0:4:0", "-1:2", "1:2:3:4"})
    test::expect_input_error([&] { parse_time_indices(bad, "--time"); }, {"--time", "FIRST:LAST"});
  for (const char* bad : {"0:1", "1:0:3", "0:1:0", "0:1:1", "x:1:2"})
    test::expect_input_error([&] { parse_time_values(bad, "--time-values"); }, {"--time-values", "T0:T1:N"});
}

TEST(TimeSeries, AStepInPartsReadsAsTheWholeStep) {
  const TimeSeries whole = read_time_series(series_file("blob.pvd"));
  const TimeSeries parts = read_time_series(series_file("blob_parts.pvd"));
  for (std::size_t s : {0u, 3u}) {
    const Volume a = read_volume_step(whole.steps[s]), b = read_volume_step(parts.steps[s]);
    ASSERT_EQ(a.dims, b.dims);
    EXPECT_EQ(a.spacing, b.spacing);
    EXPECT_EQ(a.values, b.values) << "step " << s;
  }
  const TimeSeries wave = read_time_series(series_file("wave.pvd"));
  const TimeSeries wave_parts = read_time_series(series_file("wave_parts.pvd"));
  const TetMesh m = load_mesh_step(wave.steps[1], "", {}), p = load_mesh_step(wave_parts.steps[1], "", {});
  EXPECT_EQ(m.tets.size(), p.tets.size());
  EXPECT_EQ(m.positions.size(), p.positions.size());  // the parts' shared points are one vertex each
  EXPECT_DOUBLE_EQ(m.scalar_max, p.scalar_max);
}

TEST(TimeSeries, TopologyKeySeesOnlyTheMesh) {
  const TimeSeries wave = read_time_series(series_file("wave.pvd"));
  const TetMesh a = load_mesh_step(wave.steps[0], "", {}), b = load_mesh_step(wave.steps[3], "", {});
  EXPECT_NE(a.scalars, b.scalars);
  EXPECT_EQ(topology_key(a), topology_key(b));
  const TimeSeries remesh = read_time_series(series_file("remesh.pvd"));
  const TetMesh c = load_mesh_step(remesh.steps[0], "", {}), d = load_mesh_step(remesh.steps[1], "", {});
  EXPECT_FALSE(topology_key(c) == topology_key(d));
  TetMesh moved = a;
  moved.positions[7].x += 1e-9;
  EXPECT_FALSE(topology_key(moved) == topology_key(a));
}

TEST(TimeSeries, APlanTakesOneFrameAStepAndTheRotationSpansTheRun) {
  FrameJob job;
  job.dataset = series_file("blob.pvd");
  job.rotation = parse_rotation("0,1,0", "0,90:1");
  job.time = parse_time_indices("1:3", "--time");
  const auto plan = plan_series(job);
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->steps, (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(job.rotation.frames, 3);
  EXPECT_EQ(job.rotation.angles(), (std::vector<double>{0, 30, 60}));
  FrameJob wrong = job;
  wrong.rotation = parse_rotation("0,1,0", "0,90:5");
  test::expect_input_error([&] { plan_series(wrong); }, {"--rotate", "one a step"});
  FrameJob one;
  one.dataset = "gen:blobs:8";
  EXPECT_FALSE(plan_series(one));
  one.time = parse_time_indices("0:1", "--time");
  test::expect_input_error([&] { plan_series(one); }, {"gen:blobs:8", "time series"});
}

}  // namespace
}  // namespace pvr
