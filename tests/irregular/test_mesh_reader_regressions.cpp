// Inputs that once crashed the mesh readers (the other readers: tests/io/test_reader_regressions.cpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

// A directory where a file is expected asked read_file_bytes for 2^63 - 1 bytes
// (the volume, DEM and transfer-function readers: tests/io).
TEST(CrashRegressions, DirectoriesAreRefusedAsMeshInput) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.file("x.tet"));
  test::expect_input_error([&] { read_tet_mesh(dir.file("x.tet")); }, {"x.tet", "is a directory"});
}

}  // namespace
}  // namespace pvr
