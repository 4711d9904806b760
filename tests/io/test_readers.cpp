// Every reader: real files from ../shared/data, generated files of each type
// and byte order, and each kind of bad input with its message.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "pvr/core/number_parsing.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/volume_readers.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

using test::expect_input_error;
using test::TempDir;

const glm::ivec3 kDims{4, 3, 2};

// Voxel i has value f(i), chosen to exercise each type's range (negatives for signed).
double voxel_value(std::size_t i, ScalarType t) {
  const double signed_part = (t == ScalarType::I8 || t == ScalarType::I16 || t == ScalarType::F32) ? -11.0 : 0.0;
  return signed_part + double(i) * (t == ScalarType::F32 ? 1.25 : 3.0);
}

std::string payload(ScalarType t, ByteOrder order, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) {
    const double v = voxel_value(i, t);
    switch (t) {
      case ScalarType::U8: test::append_bytes<std::uint8_t>(out, std::uint8_t(v), order); break;
      case ScalarType::I8: test::append_bytes<std::int8_t>(out, std::int8_t(v), order); break;
      case ScalarType::U16: test::append_bytes<std::uint16_t>(out, std::uint16_t(v * 300), order); break;
      case ScalarType::I16: test::append_bytes<std::int16_t>(out, std::int16_t(v * 300), order); break;
      case ScalarType::U32: test::append_bytes<std::uint32_t>(out, std::uint32_t(v), order); break;
      case ScalarType::I32: test::append_bytes<std::int32_t>(out, std::int32_t(v), order); break;
      case ScalarType::F32: test::append_bytes<float>(out, float(v), order); break;
      case ScalarType::F64: test::append_bytes<double>(out, v, order); break;
    }
  }
  return out;
}

double expected(std::size_t i, ScalarType t) {
  const double v = voxel_value(i, t);
  return (t == ScalarType::U16 || t == ScalarType::I16) ? double(std::int64_t(v * 300)) : v;
}

void expect_values(const Volume& v, ScalarType t) {
  ASSERT_EQ(v.dims, kDims);
  // 8- and 16-bit unsigned voxels are kept as stored; every other type becomes float32.
  EXPECT_EQ(v.type, t == ScalarType::U8    ? VoxelType::UInt8
                    : t == ScalarType::U16 ? VoxelType::UInt16
                                           : VoxelType::Float32)
      << scalar_type_name(t);
  EXPECT_EQ(v.bytes(), v.voxel_count() * (t == ScalarType::U8    ? 1
                                          : t == ScalarType::U16 ? 2
                                                                 : 4))
      << scalar_type_name(t);
  for (std::size_t i = 0; i < v.voxel_count(); ++i) ASSERT_DOUBLE_EQ(v.value(i), expected(i, t)) << "voxel " << i;
}

std::string nrrd_type(ScalarType t) {
  switch (t) {
    case ScalarType::U8: return "uchar";
    case ScalarType::I16: return "short";
    case ScalarType::U16: return "unsigned short";
    case ScalarType::F32: return "float";
    default: return "int";
  }
}

std::string nrrd_header(ScalarType t, ByteOrder order, const std::string& extra = "") {
  return "NRRD0004\n# test\ntype: " + nrrd_type(t) +
         "\ndimension: 3\nsizes: 4 3 2\nspacings: 1 2 0.5\nencoding: raw\n" +
         "endian: " + (order == ByteOrder::Big ? "big" : "little") + "\n" + extra;
}

const ScalarType kTypes[] = {ScalarType::U8, ScalarType::U16, ScalarType::I16, ScalarType::F32};
const ByteOrder kOrders[] = {ByteOrder::Little, ByteOrder::Big};

TEST(NrrdReader, AttachedEveryTypeAndByteOrder) {
  TempDir dir;
  for (ScalarType t : kTypes) {
    for (ByteOrder o : kOrders) {
      const std::string p = dir.write("v.nrrd", nrrd_header(t, o) + "\n" + payload(t, o, 24));
      const Volume v = read_nrrd(p);
      expect_values(v, t);
      EXPECT_EQ(v.spacing, glm::dvec3(1, 2, 0.5));
    }
  }
}

TEST(NrrdReader, DetachedHeaderWithByteSkip) {
  TempDir dir;
  dir.write("v.raw", "JUNK" + payload(ScalarType::I16, ByteOrder::Big, 24));
  const std::string p =
      dir.write("v.nhdr", nrrd_header(ScalarType::I16, ByteOrder::Big, "byte skip: 4\ndata file: v.raw\n"));
  expect_values(read_volume(p), ScalarType::I16);
  // byte skip -1: the payload is the file's last bytes, whatever precedes it.
  dir.write("end.raw", "ANY LENGTH OF JUNK" + payload(ScalarType::U16, ByteOrder::Little, 24));
  const std::string end =
      dir.write("end.nhdr", nrrd_header(ScalarType::U16, ByteOrder::Little, "byte skip: -1\ndata file: end.raw\n"));
  expect_values(read_volume(end), ScalarType::U16);
  dir.write("tiny.raw", "abc");
  const std::string tiny =
      dir.write("tiny.nhdr", nrrd_header(ScalarType::U16, ByteOrder::Little, "byte skip: -1\ndata file: tiny.raw\n"));
  expect_input_error([&] { read_volume(tiny); }, {"tiny.raw", "truncated", "expected 48 bytes"});
}

TEST(NrrdReader, SpaceDirectionsGiveSpacing) {
  TempDir dir;
  const std::string h =
      "NRRD0005\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nspace directions: (3,0,4) (0,2,0) (0,0,1)\nencoding: raw\n\n";
  const Volume v = read_nrrd(dir.write("v.nrrd", h + payload(ScalarType::U8, ByteOrder::Little, 24)));
  EXPECT_EQ(v.spacing, glm::dvec3(5, 2, 1));
}

TEST(NrrdReader, RejectsBadInput) {
  TempDir dir;
  const std::string good = payload(ScalarType::U16, ByteOrder::Little, 24);
  const auto header = nrrd_header(ScalarType::U16, ByteOrder::Little);
  const std::string trunc = dir.write("trunc.nrrd", header + "\n" + good.substr(0, 40));
  expect_input_error([&] { read_nrrd(trunc); }, {"trunc.nrrd", "offset", "truncated", "expected 48 bytes", "found 40"});
  const std::string lies = dir.write("lies.nrrd", header + "\n" + good + good);
  expect_input_error([&] { read_nrrd(lies); }, {"lies.nrrd", "size mismatch", "48", "96"});
  const std::string dims = dir.write("dims.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3\nencoding: raw\n\n");
  expect_input_error([&] { read_nrrd(dims); }, {"dims.nrrd", "line 4", "expected 3 sizes", "found 2"});
  const std::string zero =
      dir.write("zero.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 0 2\nencoding: raw\n\n");
  expect_input_error([&] { read_nrrd(zero); }, {"zero.nrrd", "line 4", "size 0"});
  const std::string type = dir.write("type.nrrd", "NRRD0004\ntype: complex\n");
  expect_input_error([&] { read_nrrd(type); }, {"type.nrrd", "line 2", "unknown type 'complex'"});
  const std::string gz = dir.write("gz.nrrd", "NRRD0004\nencoding: gzip\n");
  expect_input_error([&] { read_nrrd(gz); }, {"gz.nrrd", "line 2", "gzip", "expected raw"});
  std::string nan = payload(ScalarType::F32, ByteOrder::Little, 24);
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nan[4 * 7], &q, 4);
  const std::string nanp = dir.write("nan.nrrd", nrrd_header(ScalarType::F32, ByteOrder::Little) + "\n" + nan);
  expect_input_error([&] { read_nrrd(nanp); }, {"nan.nrrd", "offset", "voxel 7 is NaN"});
  std::string inf = payload(ScalarType::F32, ByteOrder::Big, 24);
  const float i = std::numeric_limits<float>::infinity();
  char ib[4];
  std::memcpy(ib, &i, 4);
  std::reverse(ib, ib + 4);
  std::memcpy(&inf[4 * 3], ib, 4);
  const std::string infp = dir.write("inf.nrrd", nrrd_header(ScalarType::F32, ByteOrder::Big) + "\n" + inf);
  expect_input_error([&] { read_nrrd(infp); }, {"inf.nrrd", "voxel 3 is infinite"});
  const std::string missing =
      dir.write("missing.nhdr", nrrd_header(ScalarType::U8, ByteOrder::Little, "data file: nothere.raw\n"));
  expect_input_error([&] { read_nrrd(missing); }, {"nothere.raw", "cannot open"});
  const std::string magic = dir.write("magic.nrrd", "PNG\n");
  expect_input_error([&] { read_nrrd(magic); }, {"magic.nrrd", "line 1", "not a NRRD file"});
  const std::string thin =
      dir.write("thin.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 1 2\nencoding: raw\n\n12345678");
  expect_input_error([&] { read_nrrd(thin); }, {"thin.nrrd", "at least 2 voxels"});
}

std::string mhd_header(const std::string& type, bool msb, const std::string& data_file) {
  return "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 0.5 0.5 2\nElementType = " + type +
         "\nElementByteOrderMSB = " + (msb ? "True" : "False") + "\nElementDataFile = " + data_file + "\n";
}

TEST(MetaImageReader, DetachedAndLocal) {
  TempDir dir;
  dir.write("v.raw", payload(ScalarType::U16, ByteOrder::Big, 24));
  const Volume v = read_metaimage(dir.write("v.mhd", mhd_header("MET_USHORT", true, "v.raw")));
  expect_values(v, ScalarType::U16);
  EXPECT_EQ(v.spacing, glm::dvec3(0.5, 0.5, 2));
  const std::string local = mhd_header("MET_FLOAT", false, "LOCAL") + payload(ScalarType::F32, ByteOrder::Little, 24);
  expect_values(read_volume(dir.write("v.mha", local)), ScalarType::F32);
  const std::string shorts = mhd_header("MET_SHORT", false, "LOCAL") + payload(ScalarType::I16, ByteOrder::Little, 24);
  expect_values(read_metaimage(dir.write("s.mha", shorts)), ScalarType::I16);
}

TEST(MetaImageReader, RealHeadMr) {
  const std::string path = test::shared_data("volumes/HeadMRVolume.mhd");
  const Volume v = read_volume(path);
  EXPECT_EQ(v.dims, glm::ivec3(48, 62, 42));
  EXPECT_EQ(v.spacing, glm::dvec3(4, 4, 4));
  EXPECT_GT(v.max_value, v.min_value);
}

TEST(MetaImageReader, RejectsBadInput) {
  TempDir dir;
  dir.write("short.raw", payload(ScalarType::U8, ByteOrder::Little, 20));
  const std::string p = dir.write("short.mhd", mhd_header("MET_UCHAR", false, "short.raw"));
  expect_input_error([&] { read_metaimage(p); },
                     {"short.raw", "offset 0", "truncated", "expected 24 bytes", "found 20"});
  const std::string t = dir.write("type.mhd", mhd_header("MET_COMPLEX", false, "LOCAL"));
  expect_input_error([&] { read_metaimage(t); }, {"type.mhd", "line 5", "unknown ElementType 'MET_COMPLEX'"});
  const std::string z = dir.write("zero.mhd", "NDims = 3\nDimSize = 0 3 2\n");
  expect_input_error([&] { read_metaimage(z); }, {"zero.mhd", "line 2", "DimSize 0"});
  const std::string c = dir.write("comp.mhd", "NDims = 3\nCompressedData = True\n");
  expect_input_error([&] { read_metaimage(c); }, {"comp.mhd", "line 2", "compressed"});
  const std::string g = dir.write("garbage.mhd", "hello world\n");
  expect_input_error([&] { read_metaimage(g); }, {"garbage.mhd", "line 1", "not a MetaImage header"});
  const std::string lies =
      dir.write("lies.mha", mhd_header("MET_UCHAR", false, "LOCAL") + payload(ScalarType::U8, ByteOrder::Little, 30));
  expect_input_error([&] { read_metaimage(lies); }, {"lies.mha", "size mismatch"});
}

std::string vtk_header(const std::string& mode, const std::string& type, long long points = 24) {
  return "# vtk DataFile Version 3.0\ntest volume\n" + mode +
         "\nDATASET STRUCTURED_POINTS\nDIMENSIONS 4 3 2\nSPACING 1 1 3\nORIGIN 0 0 0\nPOINT_DATA " +
         std::to_string(points) + "\nSCALARS s " + type + " 1\nLOOKUP_TABLE default\n";
}

TEST(VtkReader, BinaryIsBigEndian) {
  TempDir dir;
  const std::pair<ScalarType, const char*> types[] = {{ScalarType::U8, "unsigned_char"},
                                                      {ScalarType::U16, "unsigned_short"},
                                                      {ScalarType::I16, "short"},
                                                      {ScalarType::F32, "float"}};
  for (auto [t, name] : types) {
    const Volume v =
        read_vtk_structured_points(dir.write("b.vtk", vtk_header("BINARY", name) + payload(t, ByteOrder::Big, 24)));
    expect_values(v, t);
    EXPECT_EQ(v.spacing, glm::dvec3(1, 1, 3));
  }
}

TEST(VtkReader, Ascii) {
  TempDir dir;
  std::string body;
  for (std::size_t i = 0; i < 24; ++i) body += std::to_string(expected(i, ScalarType::F32)) + (i % 5 == 4 ? "\n" : " ");
  expect_values(read_volume(dir.write("a.vtk", vtk_header("ASCII", "float") + body)), ScalarType::F32);
}

TEST(VtkReader, RealIronProtein) {
  const Volume v = read_volume(test::shared_data("volumes/ironProt.vtk"));
  EXPECT_EQ(v.dims, glm::ivec3(68, 68, 68));
  EXPECT_GT(v.max_value, 0.0f);
}

TEST(VtkReader, RejectsBadInput) {
  TempDir dir;
  const std::string t = dir.write("t.vtk", vtk_header("BINARY", "unsigned_char") + "short");
  expect_input_error([&] { read_vtk_structured_points(t); },
                     {"t.vtk", "offset", "truncated", "expected 24 bytes", "found 5"});
  const std::string lie = dir.write("lie.vtk", vtk_header("BINARY", "unsigned_char", 25));
  expect_input_error([&] { read_vtk_structured_points(lie); }, {"lie.vtk", "POINT_DATA 25", "DIMENSIONS 4x3x2"});
  const std::string type = dir.write("type.vtk", vtk_header("BINARY", "bit"));
  expect_input_error([&] { read_vtk_structured_points(type); }, {"type.vtk", "line 9", "unknown scalar type 'bit'"});
  const std::string ascii = dir.write("nan.vtk", vtk_header("ASCII", "float") + "1 2 3\nnan 5");
  expect_input_error([&] { read_vtk_structured_points(ascii); }, {"nan.vtk", "line 12", "scalar value 3", "finite"});
  const std::string words = dir.write("words.vtk", vtk_header("ASCII", "float") + "1 2 x3");
  expect_input_error([&] { read_vtk_structured_points(words); }, {"words.vtk", "line 11", "found 'x3'"});
  const std::string few = dir.write("few.vtk", vtk_header("ASCII", "float") + "1 2 3");
  expect_input_error([&] { read_vtk_structured_points(few); },
                     {"few.vtk", "truncated", "expected 24 scalar values, found 3"});
  const std::string grid = dir.write("grid.vtk", "# vtk DataFile Version 2.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n");
  expect_input_error([&] { read_vtk_structured_points(grid); },
                     {"grid.vtk", "line 4", "UNSTRUCTURED_GRID", "expected STRUCTURED_POINTS"});
  const std::string zero =
      dir.write("zero.vtk", "# vtk DataFile Version 2.0\nx\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 0 1 1\n");
  expect_input_error([&] { read_vtk_structured_points(zero); }, {"zero.vtk", "line 5", "dimension 0"});
}

TEST(SlcReader, RealNeghip) {
  const Volume v = read_slc(test::shared_data("volumes/neghip.slc"));
  EXPECT_EQ(v.dims, glm::ivec3(66, 66, 66));
  EXPECT_EQ(v.voxel_count(), 287496u);
  // The outer one-voxel shell is zero.
  double shell = 0;
  for (int z = 0; z < 66; ++z)
    for (int y = 0; y < 66; ++y)
      for (int x = 0; x < 66; ++x)
        if (x == 0 || y == 0 || z == 0 || x == 65 || y == 65 || z == 65) shell += v.at(x, y, z);
  EXPECT_EQ(shell, 0.0);
  EXPECT_EQ(v.max_value, 255.0f);
}

// A tiny SLC with RLE slices, made by hand.
std::string tiny_slc(const std::string& dims, const std::vector<std::string>& slices) {
  std::string s = "11111\n" + dims + " 8\n1.0 1.0 2.0\n1 6 0 1\n2 1 X" + std::string(6, '\x7');
  for (const auto& slice : slices) s += std::to_string(slice.size()) + " X" + slice;
  return s;
}

TEST(SlcReader, DecodesRunsAndLiterals) {
  TempDir dir;
  // 3x2 slices: "repeat 9 x4" + "2 literals"; then 6 literals.
  const std::string a = std::string("\x04\x09\x82\x01\x02\x00", 6),
                    b = std::string("\x86\x01\x02\x03\x04\x05\x06\x00", 8);
  const Volume v = read_volume(dir.write("t.slc", tiny_slc("3 2 2", {a, b})));
  EXPECT_EQ(v.dims, glm::ivec3(3, 2, 2));
  EXPECT_EQ(v.spacing.z, 2.0);
  const float want[] = {9, 9, 9, 9, 1, 2, 1, 2, 3, 4, 5, 6};
  for (int i = 0; i < 12; ++i) EXPECT_EQ(v.value(std::size_t(i)), want[i]);
}

TEST(SlcReader, RejectsBadInput) {
  TempDir dir;
  const std::string a = std::string("\x04\x09\x82\x01\x02\x00", 6);
  const std::string p = dir.write("short.slc", tiny_slc("3 2 2", {a}));
  expect_input_error([&] { read_slc(p); }, {"short.slc", "offset", "truncated", "slice 1"});
  const std::string over = dir.write("over.slc", tiny_slc("3 2 2", {std::string("\x7f\x01\x00", 3), a}));
  expect_input_error([&] { read_slc(over); }, {"over.slc", "offset", "slice 0", "more than the 6 voxels"});
  const std::string under = dir.write("under.slc", tiny_slc("3 2 2", {std::string("\x02\x01\x00", 3), a}));
  expect_input_error([&] { read_slc(under); }, {"under.slc", "slice 0 decodes to 2 voxels, expected 6"});
  const std::string bits = dir.write("bits.slc", "11111\n3 2 2 16\n");
  expect_input_error([&] { read_slc(bits); }, {"bits.slc", "offset 12", "bits per voxel 16", "expected 8"});
  const std::string zero = dir.write("zero.slc", "11111\n3 0 2 8\n");
  expect_input_error([&] { read_slc(zero); }, {"zero.slc", "offset 8", "dimension 0"});
  const std::string magic = dir.write("magic.slc", "12345\n");
  expect_input_error([&] { read_slc(magic); }, {"magic.slc", "offset 0", "magic 11111"});
  // A real file cut short.
  const std::vector<std::uint8_t> neghip = read_file_bytes(test::shared_data("volumes/neghip.slc"));
  const std::string cut =
      dir.write("cut.slc", std::vector<std::uint8_t>(neghip.begin(), neghip.begin() + neghip.size() / 2));
  expect_input_error([&] { read_slc(cut); }, {"cut.slc", "offset", "truncated"});
}

TEST(ReadVolume, UnknownExtensionAndMissingFile) {
  expect_input_error([] { read_volume("data.xyz"); }, {"data.xyz", "unknown volume format '.xyz'"});
  expect_input_error([] { read_volume("/nonexistent/a.nrrd"); }, {"/nonexistent/a.nrrd", "cannot open"});
  expect_input_error([] { read_volume("gen:blobs:1x2"); }, {"gen:blobs:1x2", "expected N or NXxNYxNZ"});
  expect_input_error([] { read_volume("gen:cats:8"); }, {"unknown generated dataset 'cats'"});
}

TEST(ProceduralVolume, DeterministicWithEmptySpace) {
  const Volume a = read_volume("gen:blobs:32"), b = read_volume("gen:blobs:32");
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.values_u8, b.values_u8);
  EXPECT_EQ(a.values, b.values);
  std::size_t zeros = 0;
  for (std::size_t i = 0; i < a.voxel_count(); ++i) zeros += a.value(i) == 0.0f;
  EXPECT_GT(double(zeros) / a.voxel_count(), 0.5);
  EXPECT_LT(double(zeros) / a.voxel_count(), 0.95);
  EXPECT_GT(a.max_value, 200.0f);
  const Volume c = read_volume("gen:blobs:16x24x40");
  EXPECT_EQ(c.dims, glm::ivec3(16, 24, 40));
}

}  // namespace
}  // namespace pvr

namespace pvr {
namespace {

// The one X,Y,Z parser (--eye/--center/--up, --rotate's axis, pvrsh's -eye/-center/-up).
TEST(NumberParsing, Vector3TakesThreeFiniteRealsAndNothingElse) {
  EXPECT_EQ(parse_vector3("1,-2.5,3e2"), glm::dvec3(1, -2.5, 300));
  EXPECT_EQ(parse_vector3(" 0 , 1 ,0 "), glm::dvec3(0, 1, 0));
  for (const char* bad : {"", "1,2", "1,2,3,4", "1,,3", "a,b,c", "1,2,inf", "1,2,nan", "1,2,3x", ","}) {
    EXPECT_FALSE(parse_vector3(bad).has_value()) << bad;
  }
}

}  // namespace
}  // namespace pvr
