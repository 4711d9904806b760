// Inputs that once crashed the readers, each on the input that found it: bugs 2
// and 3 of the reliability issue (1 and 5: tests/tin, 4: tests/regular), grid
// sides beyond an int, directories where files belong. In a PVR_SANITIZE build
// (ASan + UBSan, halting on the first report) each failed before its fix; in a
// release build they also guard the clear errors.
#include <gtest/gtest.h>

#include <filesystem>

#include "pvr/core/transfer_function.hpp"
#include "pvr/io/height_field.hpp"
#include "pvr/io/volume_readers.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

std::string bad_input(const std::string& name) { return std::string(PVR_SOURCE_DIR) + "/../shared/bad/" + name; }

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

// ncols 4294967297 was read as 1 column (truncated to int).
TEST(CrashRegressions, GridSidesBeyondAnIntAreRefused) {
  test::TempDir dir;
  const std::string asc =
      dir.write("wide.asc", "ncols 4294967297\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n");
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
  // A detached header whose data file is its own folder.
  const std::string nhdr =
      dir.write("v.nhdr", "NRRD0005\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: .\n");
  test::expect_input_error([&] { read_volume(nhdr); }, {"v.nhdr: data file '.'", "is a directory"});
}

}  // namespace
}  // namespace pvr
