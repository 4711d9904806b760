// `pvr` as a user runs it: exit codes and one-line messages for bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace pvr {
namespace {

using Result = test::CommandResult;

// Runs pvr with the arguments (a shell fragment), capturing stderr only.
Result run_pvr(const std::string& args) {
  return test::run_command("{ " + std::string(PVR_EXECUTABLE) + " " + args + " 2>&1 >/dev/null; }");
}

std::string tf_path() { return std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf"; }

void expect_one_line_error(const std::string& args, const std::vector<std::string>& fragments) {
  const Result r = run_pvr(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  ASSERT_FALSE(r.output.empty()) << args;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "not a single line: " << r.output;
  EXPECT_EQ(r.output.rfind("pvr: ", 0), 0u) << r.output;
  for (const auto& f : fragments)
    EXPECT_NE(r.output.find(f), std::string::npos) << "missing '" << f << "' in: " << r.output;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(PvrCli, RendersAnAnimationAndWritesStats) {
  test::TempDir dir;
  const Result r =
      run_pvr("render gen:blobs:24 --tf " + std::string(PVR_SOURCE_DIR) + "/data/tf/blobs.tf --size 40x30 --out " +
              dir.file("f%03d.png") + " --rotate 0,1,0 0,360:3 --stats " + dir.file("s.json") + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"f000.png", "f001.png", "f002.png", "s.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(f))) << f;
  const Result exr = run_pvr("render gen:blobs:16 --tf " + tf_path() + " --size 8x8 --out " + dir.file("a.exr") +
                             " --quiet --reference");
  EXPECT_EQ(exr.exit_code, 0) << exr.output;
  // Frames 0 and 1 of a turn differ: compare must fail on them and pass within a tolerance they meet.
  const Result differ = run_pvr("compare " + dir.file("f000.png") + " " + dir.file("f001.png") + " --max-abs 0");
  EXPECT_EQ(differ.exit_code, 1) << differ.output;
  const Result within = run_pvr("compare " + dir.file("f000.png") + " " + dir.file("f001.png") + " --max-abs 1");
  EXPECT_EQ(within.exit_code, 0) << within.output;
}

TEST(PvrCli, BadArgumentsGiveExitTwoAndOneLine) {
  const std::string base = "render gen:blobs:8 --tf " + tf_path() + " --out /tmp/pvr-cli-x.png ";
  expect_one_line_error("render", {"dataset"});
  expect_one_line_error(base + "--bogus 3", {"--bogus"});
  expect_one_line_error(base + "--size 0x5", {"--size", "0x5"});
  expect_one_line_error(base + "--size big", {"--size", "big"});
  expect_one_line_error(base + "--step -1", {"step"});
  expect_one_line_error(base + "--step abc", {"--step"});
  expect_one_line_error(base + "--presence maybe", {"--presence", "maybe"});
  expect_one_line_error(base + "--exp cubic", {"--exp"});
  expect_one_line_error(base + "--shading toon", {"--shading"});
  expect_one_line_error(base + "--supervoxel 0", {"supervoxel"});
  expect_one_line_error(base + "--ert 0", {"early-termination"});
  expect_one_line_error(base + "--rotate 0,1 0,360:72", {"rotation axis", "X,Y,Z"});
  expect_one_line_error(base + "--rotate 0,1,0 0,360", {"rotation range", "S,E:N"});
  expect_one_line_error(base + "--rotate 0,0,0 0,360:4", {"0,0,0"});
  expect_one_line_error(base + "--rotate 0,1,0 0,360:0", {"frame count"});
  expect_one_line_error(base + "--perspective 200", {"field of view"});
  expect_one_line_error(base + "--zoom 0", {"zoom"});
  expect_one_line_error(base + "--eye 0,1,0 --center 0,0,0 --up 0,1,0", {"parallel"});
  expect_one_line_error("render gen:blobs:8 --tf " + tf_path() + " --out '/tmp/a%d%d.png'", {"--out", "one"});
  expect_one_line_error("render gen:blobs:8 --tf " + tf_path() + " --out '/tmp/a%s.png'",
                        {"--out", "integer conversion"});
  expect_one_line_error("render gen:blobs:8 --tf " + tf_path() + " --out /tmp/a.png --rotate 0,1,0 0,360:4",
                        {"frame-number"});
}

TEST(PvrCli, BadInputFilesGiveExitTwoAndWhere) {
  test::TempDir dir;
  const std::string out = " --out " + dir.file("x.png");
  expect_one_line_error("render /nonexistent/v.slc --tf " + tf_path() + out, {"/nonexistent/v.slc", "cannot open"});
  expect_one_line_error("render v.abc --tf " + tf_path() + out, {"unknown volume format"});
  expect_one_line_error("render gen:blobs:8 --tf /nonexistent/t.tf" + out, {"/nonexistent/t.tf", "cannot open"});
  const std::string bad_tf = dir.write("bad.tf", "10 0 0 1 0\n20 0 0 1\n");
  expect_one_line_error("render gen:blobs:8 --tf " + bad_tf + out, {"bad.tf", "line 2", "expected 5 numbers"});
  const std::string trunc =
      dir.write("t.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n\nabc");
  expect_one_line_error("render " + trunc + " --tf " + tf_path() + out,
                        {"t.nrrd", "offset", "truncated", "expected 64 bytes"});
  expect_one_line_error("render gen:blobs:8 --tf '{1 2 3}'" + out, {"groups of 5"});
  // Each kind of bad volume from item 4, through the program: exit 2, file and place named.
  const std::string head = "NRRD0004\ndimension: 3\nencoding: raw\nendian: little\n";
  const std::string nan = dir.write("nan.nrrd", head + "type: float\nsizes: 2 2 2\n\n" +
                                                    std::string("\0\0\0\0\0\0\xc0\x7f", 8) + std::string(24, '\0'));
  expect_one_line_error("render " + nan + " --tf " + tf_path() + out, {"nan.nrrd", "offset", "voxel 1 is NaN"});
  const std::string lies = dir.write("lies.nrrd", head + "type: uchar\nsizes: 2 2 2\n\n" + std::string(9, 'x'));
  expect_one_line_error("render " + lies + " --tf " + tf_path() + out, {"lies.nrrd", "size mismatch"});
  const std::string zero = dir.write("zero.nrrd", head + "type: uchar\nsizes: 2 0 2\n\n");
  expect_one_line_error("render " + zero + " --tf " + tf_path() + out, {"zero.nrrd", "line 6", "size 0"});
  const std::string type = dir.write("type.mhd", "NDims = 3\nDimSize = 2 2 2\nElementType = MET_LONG_LONG\n");
  expect_one_line_error("render " + type + " --tf " + tf_path() + out, {"type.mhd", "line 3", "unknown ElementType"});
  const std::string dims =
      dir.write("dims.vtk", "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2\n");
  expect_one_line_error("render " + dims + " --tf " + tf_path() + out, {"dims.vtk", "line 5", "DIMENSIONS nx ny nz"});
  const std::string slc = dir.write("cut.slc", "11111\n4 4 4 8\n1 1 1\n1 6 0 1\n0 0 X3 X\x03");
  expect_one_line_error("render " + slc + " --tf " + tf_path() + out, {"cut.slc", "offset", "slice 0"});
}

// The reliability issue's five crashes, as its users ran them: one line, exit 2.
TEST(PvrCli, OnceCrashingInputsGiveOneLine) {
  test::TempDir dir;
  const std::string bad = std::string(PVR_SOURCE_DIR) + "/../shared/bad/";
  const std::string out = " --out " + dir.file("o.png");
  const Result tin = run_pvr("tin " + test::shared_data("terrain/landlab_west_bijou_escarpment_129x67.asc") +
                             " --epsilon 1 --out " + dir.file("o.obj"));
  EXPECT_EQ(tin.exit_code, 0) << tin.output;
  expect_one_line_error("tin " + bad + "repro_usgs_y1e300.dem --epsilon 1 --out " + dir.file("u.obj"),
                        {"repro_usgs_y1e300.dem", "too many rows"});
  expect_one_line_error("render gen:blobs:16 --tf " + bad + "repro_tf_huge.tf --size 16x16" + out,
                        {"repro_tf_huge.tf", "span more than the largest double"});
  expect_one_line_error("render gen:blobs:16 --tf " + tf_path() + " --size 16x16 --zoom 1e-308" + out, {"zoom"});
  expect_one_line_error("render gen:blobs:16 --tf " + tf_path() + " --size 16x16 --step 1e-9" + out,
                        {"samples per ray"});
  const std::string nrrd = dir.write("thin.nrrd",
                                     "NRRD0005\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nspacings: 1 1 1e-308\n"
                                     "encoding: raw\n\n" +
                                         std::string(64, '\x40'));
  expect_one_line_error("render " + nrrd + " --tf " + tf_path() + " --size 16x16" + out,
                        {"thin.nrrd", "line 5", "too small"});
  std::string asc = "ncols 6\nnrows 5\nxllcorner 0\nyllcorner 0\ncellsize 1\n";
  for (int i = 0; i < 30; ++i) asc += (i == 14 ? "-1e308" : std::to_string(i % 6)) + (i % 6 == 5 ? "\n" : " ");
  const std::string deep = dir.write("deep.asc", asc);
  expect_one_line_error("tin " + deep + " --method insertion --epsilon 1 --out " + dir.file("d.obj"),
                        {"deep.asc", "height -1e+308", "out of range"});
  // TINs, like images, go into folders that do not exist yet.
  const Result nested = run_pvr("tin " + test::shared_data("terrain/landlab_west_bijou_escarpment_129x67.asc") +
                                " --epsilon 5 --out " + dir.file("new/folder/t.ply"));
  EXPECT_EQ(nested.exit_code, 0) << nested.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("new/folder/t.ply")));
}

// Headers that claim far more than their file holds are refused from the file's
// size, before anything is allocated: run under a 1 GB address-space limit, each
// ends with its one line (not std::bad_alloc, not minutes of swapping).
TEST(PvrCli, HeadersClaimingMoreThanTheFileHoldsAreRefusedBeforeAllocating) {
  test::TempDir dir;
  const std::string tf = " --tf " + tf_path() + " --size 8x8 --out " + dir.file("o.png");
  const auto refused = [&](const std::string& args, const std::vector<std::string>& fragments) {
    const Result r =
        test::run_command("(ulimit -v 1000000; " + std::string(PVR_EXECUTABLE) + " " + args + " 2>&1 >/dev/null)");
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "not a single line: " << r.output;
    for (const auto& f : fragments) EXPECT_NE(r.output.find(f), std::string::npos) << r.output << "\nmissing: " << f;
  };
  const std::string nrrd =
      dir.write("big.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1200 1200 1200\nencoding: raw\n\nabc");
  refused("render " + nrrd + tf, {"big.nrrd", "truncated", "1728000000 bytes"});
  const std::string mhd = dir.write(
      "big.mha", "NDims = 3\nDimSize = 1200 1200 1200\nElementType = MET_FLOAT\nElementDataFile = LOCAL\nabc");
  refused("render " + mhd + tf, {"big.mha", "truncated"});
  const std::string vtk =
      dir.write("big.vtk",
                "# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 1200 1200 1200\n"
                "POINT_DATA 1728000000\nSCALARS s float\nLOOKUP_TABLE default\n1 2 3\n");
  refused("render " + vtk + tf, {"big.vtk", "truncated", "ASCII scalars"});
  const std::string tet = dir.write("big.tet", "TET\n300000000 0\n");
  refused("render " + tet + tf, {"big.tet", "truncated", "300000000 values"});
  const std::string ug = dir.write(
      "big_ug.vtk", "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 300000000 float\n0 0 0\n");
  refused("render " + ug + tf, {"big_ug.vtk", "truncated", "POINTS"});
  const std::string node = dir.write("big.node", "300000000 3 1 0\n1 0 0 0 0\n");
  dir.write("big.ele", "1 4 0\n1 1 1 1 1\n");
  refused("render " + node + tf, {"big.node", "truncated", "the points"});
  const std::string asc =
      dir.write("big.asc", "ncols 30000\nnrows 20000\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n");
  refused("tin " + asc + " --epsilon 1 --out " + dir.file("t.obj"), {"big.asc", "truncated", "30000x20000"});
  // A 300-byte TIFF whose header says 30000x30000 16-bit pixels, uncompressed.
  std::string tif = std::string("II*\0\x08\0\0\0", 8);
  const auto u16 = [&](unsigned v) { tif += char(v & 255), tif += char(v >> 8); };
  const auto u32 = [&](unsigned v) { u16(v & 0xffff), u16(v >> 16); };
  const unsigned entries[][3] = {{256, 4, 30000}, {257, 4, 30000}, {258, 3, 16},    {259, 3, 1},           {262, 3, 1},
                                 {273, 4, 200},   {277, 3, 1},     {278, 4, 30000}, {279, 4, 1800000000u}, {339, 3, 1}};
  u16(10);
  for (const auto& e : entries) {
    u16(e[0]), u16(e[1]), u32(1);
    if (e[1] == 3) u16(e[2]), u16(0);
    else u32(e[2]);
  }
  u32(0);
  tif.resize(300, '\0');
  refused("tin " + dir.write("lie.tif", tif) + " --epsilon 1 --out " + dir.file("t.obj"),
          {"lie.tif", "truncated", "30000x30000 pixels"});
}

// --max-memory (default: the machine's memory, or a lower ulimit) refuses data and
// images that cannot fit before they are allocated, naming what asked and the option.
TEST(PvrCli, MemoryLimitRefusesWhatCannotFitBeforeAllocating) {
  test::TempDir dir;
  const std::string out = " --out " + dir.file("o.png");
  expect_one_line_error(
      "render gen:blobs:1100 --tf " + tf_path() + out + " --max-memory 2G",
      {"gen:blobs", "1100x1100x1100 float32 voxels", "needs 5.0 GiB", "limit of 2.0 GiB (--max-memory)"});
  expect_one_line_error("--max-memory 4G render gen:blobs:16 --size 16384x16384 --tf " + tf_path() + out,
                        {"--size 16384x16384: the image", "limit of 4.0 GiB"});
  // The default follows a lower address-space limit.
  const Result limited =
      test::run_command("(ulimit -v 3000000; " + std::string(PVR_EXECUTABLE) +
                        " render gen:blobs:16 --size 16384x16384 --tf " + tf_path() + out + " 2>&1 >/dev/null)");
  EXPECT_EQ(limited.exit_code, 2) << limited.output;
  EXPECT_NE(limited.output.find("--size 16384x16384: the image: needs 5.0 GiB, more than the memory limit of 2.9 GiB"),
            std::string::npos)
      << limited.output;
  const std::string dem = test::shared_data("terrain/SainteHelens.dem");
  expect_one_line_error("tin " + dem + " --epsilon 5 --out " + dir.file("t.obj") + " --max-memory 1M",
                        {"SainteHelens.dem: 327x466 heights", "(--max-memory)"});
  const std::string fin = test::shared_data("plot3d/bluntfinxyz.bin");
  expect_one_line_error("render " + fin + " --q " + test::shared_data("plot3d/bluntfinq.bin") + " --tf " + tf_path() +
                            " --size 8x8" + out + " --max-memory 4M",
                        {"bluntfinxyz.bin", "tetrahedra", "(--max-memory)"});
  for (const char* bad : {"4Q", "100k", "-1G", "lots"}) {
    expect_one_line_error("render gen:blobs:16 --tf " + tf_path() + out + " --max-memory " + bad,
                          {"--max-memory: expected a size such as 4G", bad});
  }
  // Within the limit, nothing changes.
  const Result fine = run_pvr("render gen:blobs:16 --tf " + tf_path() + " --size 16x16" + out + " --max-memory 64M");
  EXPECT_EQ(fine.exit_code, 0) << fine.output;
}

TEST(PvrCli, TinFromAnEsriGrid) {
  test::TempDir dir;
  const std::string dem = test::shared_data("terrain/landlab_west_bijou_escarpment_129x67.asc");
  const Result r = run_pvr("tin " + dem + " --epsilon 2 --out " + dir.file("t.off") + " --stats " + dir.file("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream stats(dir.file("s.json"));
  std::stringstream text;
  text << stats.rdbuf();
  EXPECT_NE(text.str().find("\"covers_exactly_once\": true"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("\"method\": \"decimation\""), std::string::npos) << text.str();  // the default
  EXPECT_NE(text.str().find("\"start\": \"insertion\""), std::string::npos) << text.str();
  std::ifstream off(dir.file("t.off"));
  std::string magic;
  off >> magic;
  EXPECT_EQ(magic, "OFF");
  expect_one_line_error("tin " + dem + " --epsilon -1", {"epsilon"});
  expect_one_line_error("tin " + dem, {"--epsilon"});
  expect_one_line_error("tin " + dem + " --epsilon 1 --hierarchy 3,2", {"one of --epsilon"});
  expect_one_line_error("tin " + dem + " --hierarchy 3,4", {"must decrease"});
  expect_one_line_error("tin " + dem + " --epsilon 1 --window 100,0,120,67", {"window 120x67 at (100, 0) leaves"});
  expect_one_line_error("tin " + dem + " --epsilon 1 --window 1,2,3", {"C0,R0,W,H"});
  expect_one_line_error("tin " + dem + " --epsilon 1 --method fastest", {"--method"});
  expect_one_line_error("tin " + dem + " --epsilon 1 --method greedy-cuts --start insertion",
                        {"--start needs --method decimation"});
  expect_one_line_error("tin " + dem + " --epsilon 1 --start insertion --feasibility strong", {"--start greedy-cuts"});
  expect_one_line_error("tin " + dem + " --epsilon 1 --start decimation", {"--start"});
  expect_one_line_error("tin " + dem + " --epsilon 1 --time-budget -1", {"--time-budget"});
  expect_one_line_error("tin " + dem + " --epsilon 1 --features " + dir.write("bad.txt", "point 1 2\nedge 1 2 3 4\n"),
                        {"bad.txt:2", "unknown feature"});
  expect_one_line_error("tin " + dem + " --epsilon 1 --features " + dir.write("out.txt", "point 500 2\n"),
                        {"out.txt:1", "outside", "(500, 2)", "landlab_west_bijou"});
  expect_one_line_error("tin /nonexistent.asc --epsilon 1", {"/nonexistent.asc", "cannot open"});
  expect_one_line_error("tin " + dem + " --epsilon 1 --out " + dir.file("t.stl"), {"unknown TIN format"});
  expect_one_line_error("tin x.raw --raw 3x --epsilon 1", {"WxH:TYPE"});
}

TEST(PvrCli, TinWithHolesFeaturesHierarchyPreviewAndBaseline) {
  test::TempDir dir;
  const std::string dem = test::shared_data("terrain/SainteHelens.dem");  // a NODATA mask around the coverage
  const std::string features = dir.write("f.txt", "# a vent and a ridge\npoint 200 230\nline 150 200 250 260\n");
  const Result r = run_pvr("tin " + dem + " --hierarchy 40,10 --features " + features + " --out " + dir.file("h.obj") +
                           " --png " + dir.file("p.png") + " --stats " + dir.file("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"h_e40.obj", "h_e10.obj", "p_e40.png", "p_e10.png"}) {
    EXPECT_TRUE(std::ifstream(dir.file(f)).good()) << f;
  }
  std::stringstream text;
  text << std::ifstream(dir.file("s.json")).rdbuf();
  EXPECT_EQ(count_of(text.str(), "\"covers_exactly_once\": true"), 2u) << text.str();
  EXPECT_EQ(count_of(text.str(), "\"features_kept\": true"), 2u) << text.str();
  const Result b = run_pvr("tin " + dem + " --epsilon 10 --method insertion --stats " + dir.file("b.json"));
  ASSERT_EQ(b.exit_code, 0) << b.output;
  std::stringstream baseline;
  baseline << std::ifstream(dir.file("b.json")).rdbuf();
  EXPECT_NE(baseline.str().find("\"covers_exactly_once\": true"), std::string::npos) << baseline.str();
  EXPECT_NE(baseline.str().find("\"method\": \"insertion\""), std::string::npos);
}

// --write-dem: the DEM as simplified (a window of St Helens, NODATA mask and
// all) written as an ESRI grid reads back to the same samples and the same TIN.
TEST(PvrCli, TinWritesTheDemItSimplifiesForOtherTools) {
  test::TempDir dir;
  const std::string dem = test::shared_data("terrain/SainteHelens.dem");
  const Result a = run_pvr("tin " + dem + " --window 0,150,200,120 --epsilon 5 --write-dem " + dir.file("w.asc") +
                           " --stats " + dir.file("a.json"));
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const Result b = run_pvr("tin " + dir.file("w.asc") + " --epsilon 5 --stats " + dir.file("b.json"));
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const auto field = [&](const std::string& file, const std::string& key) {
    std::stringstream text;
    text << std::ifstream(dir.file(file)).rdbuf();
    const std::size_t at = text.str().find("\"" + key + "\": ");
    EXPECT_NE(at, std::string::npos) << key << " in " << text.str();
    return at == std::string::npos ? std::string() : text.str().substr(at, text.str().find_first_of(",\n}", at) - at);
  };
  for (const char* key : {"triangles", "valid_samples", "vertices"})
    EXPECT_EQ(field("a.json", key), field("b.json", key));
  EXPECT_NE(field("a.json", "valid_samples"), "\"valid_samples\": 24000");  // the window holds NODATA
  expect_one_line_error("tin " + dem + " --epsilon 5 --write-dem /nonexistent/w.asc",
                        {"/nonexistent/w.asc", "cannot write"});
}

// `pvr render MESH`: the shared VTK mesh and the Blunt Fin (PLOT3D), stats,
// the per-scanline CSV, the reference, and the flags of the other renderer refused.
TEST(PvrCli, RendersTetrahedralMeshes) {
  test::TempDir dir;
  const std::string mesh = test::shared_data("tets/tetraMesh.vtk");
  const std::string tf = "--tf '{0 0.1 0.2 0.9 0.02} {0.5 0.9 0.8 0.1 0.3} {1 1 0.1 0.1 0.05}'";
  Result r = run_pvr("render " + mesh + " " + tf + " --size 64x48 --out " + dir.file("m.png") + " --stats " +
                     dir.file("m.json") + " --scanline-stats " + dir.file("m.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("160 tetrahedra"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("reoriented"), std::string::npos) << r.output;  // the file lists 80 of them inverted
  std::ifstream json(dir.file("m.json"));
  const std::string stats((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  for (const char* key : {"\"tetrahedra\": 160", "\"bytes_per_tet\"", "\"intervals\"", "\"integration\": \"exact\""})
    EXPECT_NE(stats.find(key), std::string::npos) << key << " in " << stats;
  std::ifstream csv(dir.file("m.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "frame,row,active_tets,active_edges,segments,events,seconds");
  std::size_t rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_GT(rows, 10u);
  r = run_pvr("render " + mesh + " " + tf + " --size 64x48 --reference --quiet --out " + dir.file("r.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = run_pvr("compare " + dir.file("m.png") + " " + dir.file("r.png") + " --max-abs 0.0157");
  EXPECT_EQ(r.exit_code, 0) << r.output;

  const std::string fin =
      test::shared_data("plot3d/bluntfinxyz.bin") + " --q " + test::shared_data("plot3d/bluntfinq.bin");
  r = run_pvr("render " + fin +
              " --field pressure --stride 4 --tf '{0.6 0 0 1 0} {0.8 1 1 0 0.3}' --size 40x20 --integration "
              "preintegrated --order tree --threads 2 --rotate 0,1,0 0,90:2 --perspective 30 --out " +
              dir.file("fin%d.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("fin1.png")));

  const std::string out = " --out " + dir.file("x.png");
  expect_one_line_error("render " + mesh + " " + tf + out + " --step 0.2", {"--step", "regular volumes only"});
  expect_one_line_error("render " + mesh + " " + tf + out + " --shading phong", {"--shading", "regular volumes only"});
  expect_one_line_error("render gen:blobs:8 --tf " + tf_path() + out + " --integration midpoint",
                        {"--integration", "meshes only"});
  expect_one_line_error("render " + mesh + " " + tf + out + " --stride 2", {"--stride", "PLOT3D"});
  expect_one_line_error("render " + fin + " " + tf + out + " --field vorticity", {"--field", "vorticity"});
  expect_one_line_error("render " + mesh + " " + tf + out + " --unit-length -1", {"--unit-length"});
  expect_one_line_error("render " + mesh + " " + tf + out + " --quiet --perspective 40 --eye 0,0,0 --center 0,0,-1",
                        {"eye plane"});
  const std::string cut = dir.write("cut.tet", "TET\n4 1\n0 0 0 0\n1 0 0 0\n");
  expect_one_line_error("render " + cut + " " + tf + out, {"cut.tet", "ends"});
  const std::string bad = dir.write("bad.tet", "TET\n4 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 1 2 4\n");
  expect_one_line_error("render " + bad + " " + tf + out, {"bad.tet", "line 7", "index 3 of tetrahedron 0"});
  r = test::run_command("timeout -k 5 60 mpirun --allow-run-as-root --oversubscribe -np 2 " +
                        std::string(PVR_EXECUTABLE) + " render " + mesh + " " + tf + out + " 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("at least 3 ranks"), std::string::npos) << r.output;
  expect_one_line_error("render " + mesh + " " + tf + out + " --cluster r,2", {"--cluster", "mpirun"});
  expect_one_line_error("render " + mesh + " " + tf + out + " --balance content", {"--balance", "content"});
  expect_one_line_error("render gen:blobs:8 --tf " + tf_path() + out + " --balance work", {"--balance", "work"});
}

TEST(PvrCli, HelpExitsZeroAndNamesTheProgram) {
  const std::string cmd = std::string(PVR_EXECUTABLE) + " render --help >/dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0);
  const test::CommandResult help = test::run_command(std::string(PVR_EXECUTABLE) + " --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("Usage: pvr [OPTIONS] SUBCOMMAND"), std::string::npos) << help.output;
}

}  // namespace
}  // namespace pvr
