// DEM readers (issue 6, item 1): real files, generated ones, and bad input.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <limits>

#include "pvr/io/height_field.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

using test::expect_input_error;

std::pair<double, double> valid_range(const HeightField& h) {
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < h.heights.size(); ++i) {
    if (!h.valid[i]) continue;
    lo = std::min(lo, h.heights[i]);
    hi = std::max(hi, h.heights[i]);
  }
  return {lo, hi};
}

TEST(HeightField, SharedEsriGrids) {
  const HeightField boulder = read_height_field(test::shared_data("terrain/landlab_SRTMGL3_boulder_240x144.asc"));
  EXPECT_EQ(boulder.width, 240);
  EXPECT_EQ(boulder.height, 144);
  EXPECT_EQ(boulder.valid_count(), 240u * 144u);
  EXPECT_EQ(valid_range(boulder), std::make_pair(1943.0, 3286.0));
  const HeightField bijou = read_height_field(test::shared_data("terrain/landlab_west_bijou_escarpment_129x67.asc"));
  EXPECT_EQ(bijou.width, 129);
  EXPECT_EQ(bijou.height, 67);
  const HeightField runout = read_height_field(test::shared_data("terrain/landlab_pre_runout_DEM_80x122.asc"));
  EXPECT_EQ(runout.width, 80);
  EXPECT_EQ(runout.height, 122);
  EXPECT_EQ(runout.valid_count(), 80u * 122u - 122u);  // one NODATA column
  EXPECT_DOUBLE_EQ(runout.dx, 10.0);
}

TEST(HeightField, SharedUsgsDemIsNotARectangle) {
  const HeightField h = read_height_field(test::shared_data("terrain/SainteHelens.dem"));
  EXPECT_EQ(h.width, 327);  // profiles
  EXPECT_GE(h.height, 464);
  EXPECT_LT(h.valid_count(), std::size_t(h.width) * h.height);  // the mask covers what profiles miss
  EXPECT_EQ(valid_range(h), std::make_pair(682.0, 2543.0));
  EXPECT_DOUBLE_EQ(h.dx, 30.0);
  // Profiles are 8 to 464 points long.
  int shortest = 1 << 30, longest = 0;
  for (int c = 0; c < h.width; ++c) {
    int n = 0;
    for (int r = 0; r < h.height; ++r) n += h.is_valid(c, r);
    shortest = std::min(shortest, n);
    longest = std::max(longest, n);
  }
  EXPECT_EQ(shortest, 8);
  EXPECT_EQ(longest, 464);
}

TEST(HeightField, UsgsDemCutShort) {
  test::TempDir dir;
  const auto bytes = read_file_bytes(test::shared_data("terrain/SainteHelens.dem"));
  const std::string cut = dir.write("cut.dem", std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 5000));
  expect_input_error([&] { read_usgs_dem(cut); }, {"cut.dem", "offset", "truncated"});
  const std::string tiny = dir.write("tiny.dem", std::string(100, ' '));
  expect_input_error([&] { read_usgs_dem(tiny); }, {"tiny.dem", "1024-byte A record"});
}

// Two profiles of 3 elevations, 3e8 m apart in y at 30 m rows: a grid of 2x10^7
// mostly void cells, refused before it is allocated.
TEST(HeightField, UsgsProfilesFarApartAreRefusedBeforeAllocating) {
  test::TempDir dir;
  auto bytes = read_file_bytes(std::string(PVR_SOURCE_DIR) + "/../shared/bad/repro_usgs_y1e300.dem");
  const std::string y = "                  0.3D+09";
  std::copy(y.end() - 24, y.end(), bytes.begin() + 1024 + 48);  // the first profile's y, columns 49-72
  const std::string far = dir.write("far.dem", bytes);
  expect_input_error([&] { read_usgs_dem(far); },
                     {"far.dem", "profiles span 10000003 rows of 2 profiles", "holds 6 elevations", "at most 4 times"});
}

TEST(HeightField, EsriWithNodataAndCentres) {
  test::TempDir dir;
  const std::string p = dir.write("g.asc",
                                  "NCOLS 3\nnrows 2\nxllcenter 100\nyllcenter 200\ncellsize 5\nnodata_value -1\n"
                                  "1 2 -1\n4 5.5 6\n");
  const HeightField h = read_esri_ascii(p);
  EXPECT_EQ(h.valid_count(), 5u);
  EXPECT_FALSE(h.is_valid(2, 0));
  EXPECT_DOUBLE_EQ(h.at(1, 1), 5.5);
  EXPECT_DOUBLE_EQ(h.x0, 100);
  EXPECT_DOUBLE_EQ(h.y0, 205);  // row 0 is the northern one
}

TEST(HeightField, EsriRejectsBadInput) {
  test::TempDir dir;
  const std::string head = "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n";
  const std::string few = dir.write("few.asc", head + "1 2 3\n4\n");
  expect_input_error([&] { read_esri_ascii(few); },
                     {"few.asc", "line 7", "truncated", "expected 6 heights", "found 4"});
  const std::string many = dir.write("many.asc", head + "1 2 3\n4 5 6\n7\n");
  expect_input_error([&] { read_esri_ascii(many); }, {"many.asc", "line 8", "more values"});
  const std::string word = dir.write("word.asc", head + "1 2 3\n4 x 6\n");
  expect_input_error([&] { read_esri_ascii(word); }, {"word.asc", "line 7", "found 'x'"});
  const std::string nan = dir.write("nan.asc", head + "1 2 3\n4 nan 6\n");
  expect_input_error([&] { read_esri_ascii(nan); }, {"nan.asc", "line 7", "'nan'"});
  const std::string nocols = dir.write("nocols.asc", "nrows 2\ncellsize 1\n1 2\n");
  expect_input_error([&] { read_esri_ascii(nocols); }, {"nocols.asc", "no 'ncols'"});
  const std::string zero = dir.write("zero.asc", "ncols 0\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1\n");
  expect_input_error([&] { read_esri_ascii(zero); }, {"zero.asc", "positive"});
}

TEST(HeightField, SrtmHgt) {
  test::TempDir dir;
  std::string bytes(1201 * 1201 * 2, '\0');
  const auto put = [&](int c, int r, std::int16_t v) {
    bytes[2 * (std::size_t(r) * 1201 + c)] = char((v >> 8) & 0xff);  // big-endian
    bytes[2 * (std::size_t(r) * 1201 + c) + 1] = char(v & 0xff);
  };
  put(0, 0, 1234);
  put(5, 7, -32768);  // a void
  put(1200, 1200, -20);
  const HeightField h = read_height_field(dir.write("N40W105.hgt", bytes));
  EXPECT_EQ(h.width, 1201);
  EXPECT_DOUBLE_EQ(h.at(0, 0), 1234);
  EXPECT_DOUBLE_EQ(h.at(1200, 1200), -20);
  EXPECT_FALSE(h.is_valid(5, 7));
  EXPECT_EQ(h.valid_count(), 1201u * 1201u - 1u);
  EXPECT_DOUBLE_EQ(h.x0, -105);
  EXPECT_DOUBLE_EQ(h.y0, 41);
  const std::string odd = dir.write("N00E000.hgt", std::string(1000, '\0'));
  expect_input_error([&] { read_srtm_hgt(odd); }, {"N00E000.hgt", "1201x1201", "found 1000 bytes"});
}

TEST(HeightField, RawWithLayout) {
  test::TempDir dir;
  const RawDemLayout l = parse_raw_dem_layout("3x2:float32:little:nodata=-9999");
  EXPECT_EQ(l.width, 3);
  EXPECT_EQ(l.type, ScalarType::F32);
  const float v[6] = {1, std::numeric_limits<float>::quiet_NaN(), -9999, 4, 5, 6};
  const HeightField h = read_raw_dem(dir.write("a.raw", std::string(reinterpret_cast<const char*>(v), sizeof v)), l);
  EXPECT_EQ(h.valid_count(), 4u);  // NaN and NODATA are voids
  const std::string short_file = dir.write("b.raw", std::string(10, '\0'));
  expect_input_error([&] { read_raw_dem(short_file, l); }, {"b.raw", "truncated", "expected 24 bytes"});
  expect_input_error([] { parse_raw_dem_layout("3x2:complex"); }, {"WxH:TYPE"});
  expect_input_error([] { parse_raw_dem_layout("0x2:int16"); }, {"WxH:TYPE"});
}

// Floating-point heights in either byte order, both widths: the same heights.
TEST(HeightField, RawFloatsInEitherByteOrder) {
  test::TempDir dir;
  const double heights[4] = {1.5, -2.25, 1e6 + 0.125, 3.0e-3};
  for (const ByteOrder order : {ByteOrder::Little, ByteOrder::Big}) {
    const std::string name = order == ByteOrder::Little ? "little" : "big";
    SCOPED_TRACE(name);
    std::string f32, f64;
    for (const double h : heights) test::append_bytes(f32, float(h), order), test::append_bytes(f64, h, order);
    const HeightField f =
        read_raw_dem(dir.write("f32_" + name + ".raw", f32), parse_raw_dem_layout("2x2:float32:" + name));
    const HeightField d =
        read_raw_dem(dir.write("f64_" + name + ".raw", f64), parse_raw_dem_layout("2x2:float64:" + name));
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(f.heights[i], double(float(heights[i])));
      EXPECT_EQ(d.heights[i], heights[i]);
    }
  }
}

TEST(HeightField, GeoTiffThroughOpenImageIO) {
  test::TempDir dir;
  const std::string p = dir.file("dem.tif");
  const float z[6] = {10, 20, 30, 40, 50, 60};
  auto out = OIIO::ImageOutput::create(p);
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(3, 2, 1, OIIO::TypeDesc::FLOAT);
  ASSERT_TRUE(out->open(p, spec) && out->write_image(OIIO::TypeDesc::FLOAT, z) && out->close());
  const HeightField h = read_height_field(p);
  EXPECT_EQ(h.width, 3);
  EXPECT_EQ(h.height, 2);
  EXPECT_DOUBLE_EQ(h.at(2, 1), 60);
  expect_input_error([] { read_height_field("terrain.xyz"); }, {"unknown DEM format '.xyz'"});
}

// Integer GeoTIFFs (SRTM's are int16) hold heights, not intensities: OpenImageIO's
// float conversion would give 1234 / 32767.
TEST(HeightField, IntegerGeoTiffKeepsItsHeights) {
  test::TempDir dir;
  const std::string signed_path = dir.file("i16.tif"), unsigned_path = dir.file("u16.tif");
  const std::int16_t z[6] = {-12, 0, 1234, 4321, -32767, 8848};
  auto out = OIIO::ImageOutput::create(signed_path);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(signed_path, OIIO::ImageSpec(3, 2, 1, OIIO::TypeDesc::INT16)) &&
              out->write_image(OIIO::TypeDesc::INT16, z) && out->close());
  const HeightField h = read_height_field(signed_path);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(h.at(i % 3, i / 3), z[i]) << i;
  const std::uint16_t u[4] = {0, 1, 65535, 3000};
  out = OIIO::ImageOutput::create(unsigned_path);
  ASSERT_TRUE(out->open(unsigned_path, OIIO::ImageSpec(2, 2, 1, OIIO::TypeDesc::UINT16)) &&
              out->write_image(OIIO::TypeDesc::UINT16, u) && out->close());
  const HeightField hu = read_height_field(unsigned_path);
  EXPECT_DOUBLE_EQ(hu.at(0, 1), 65535);
  EXPECT_DOUBLE_EQ(hu.at(1, 1), 3000);
}

// A TIFF whose magic number is damaged ("M\x03" for "MM") is refused as a TIFF. It
// is not handed to OpenImageIO's other readers: its RLA reader (2.4) aborted the
// process on these bytes, found by the readers' fuzzer.
TEST(HeightField, DamagedTiffIsRefusedAsATiff) {
  test::TempDir dir;
  std::string bytes(
      "\x4d\x03\x00\x00\x00\x01\x00\x05\x00\x00\x01\x01\x00\x03\x00\x00"
      "\x00\x01\x00\x03\x00\x00\x01\x02\x00\x03\x00\x00\x00\x01\x00\x01"
      "\x00\x00\x01\x11\x00\x04\x00\x00\x00\x01\x00\x00\x00\x92\x00\x01"
      "\x08\x00\x01\x16\x00\x03\x00\x0a\x00\x00\x00\x00\x00\x00\x00\x00",
      56);
  bytes.resize(756, '\0');
  const std::string p = dir.write("damaged.tif", bytes);
  expect_input_error([&] { read_height_field(p); }, {"damaged.tif", "cannot read image as tiff"});
}

}  // namespace
}  // namespace pvr
