// XDMF 3 over HDF5 (tests/data/xdmf, written with h5py from the VTK-written
// series): temporal collections of regular and tetrahedral grids read as the
// VTK files they were made from, dolfinx's xi:include, Mixed and Hexahedron
// topologies, and each malformed file refused naming the file or the dataset.
#include <gtest/gtest.h>

#include "pvr/io/time_series.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/io/xdmf_file.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/mesh/mesh_source.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

std::string xdmf(const std::string& name) { return std::string(PVR_SOURCE_DIR) + "/tests/data/xdmf/" + name; }
std::string vtk_series(const std::string& name) {
  return std::string(PVR_SOURCE_DIR) + "/tests/data/time_series/" + name;
}

TEST(Xdmf, ATemporalCollectionOfImagesIsTheVtiSeries) {
  ASSERT_TRUE(is_time_series(xdmf("blob.xdmf")));
  const TimeSeries s = read_time_series(xdmf("blob.xdmf"));
  ASSERT_EQ(s.steps.size(), 4u);
  const TimeSeries vti = read_time_series(vtk_series("blob.pvd"));
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(s.steps[i].time, vti.steps[i].time);
    EXPECT_EQ(s.steps[i].grid, int(i));
    const Volume a = read_volume_step(s.steps[i]), b = read_volume_step(vti.steps[i]);
    ASSERT_EQ(a.dims, b.dims);
    EXPECT_EQ(a.spacing, b.spacing);
    EXPECT_EQ(a.values, b.values) << "step " << i;
  }
}

TEST(Xdmf, DolfinxsIncludedMeshIsTheVtuSeries) {
  const TimeSeries s = read_time_series(xdmf("wave.xdmf"));
  ASSERT_EQ(s.steps.size(), 4u);
  EXPECT_TRUE(is_mesh_dataset(xdmf("wave.xdmf")));
  const TimeSeries vtu = read_time_series(vtk_series("wave.pvd"));
  for (std::size_t i : {0u, 3u}) {
    // The same mesh (the .vtu reader numbers points by first use, XDMF keeps the file's order).
    const TetMesh a = load_mesh_step(s.steps[i], "", {}), b = load_mesh_step(vtu.steps[i], "", {});
    EXPECT_EQ(a.positions.size(), b.positions.size());
    EXPECT_EQ(a.tets.size(), b.tets.size());
    EXPECT_EQ(a.lo, b.lo);
    EXPECT_EQ(a.hi, b.hi);
    EXPECT_DOUBLE_EQ(a.scalar_min, b.scalar_min) << "step " << i;
    EXPECT_DOUBLE_EQ(a.scalar_max, b.scalar_max) << "step " << i;
  }
  // The steps share their mesh: the same topology, as a fixed mesh series needs.
  EXPECT_EQ(topology_key(load_mesh_step(s.steps[1], "", {})), topology_key(load_mesh_step(s.steps[2], "", {})));
}

TEST(Xdmf, MixedAndHexahedronTopologiesSplitAsVtksCells) {
  for (const auto& [x, v] : {std::pair{"mixed.xdmf", "mixed.vtu"}, std::pair{"hexes.xdmf", "hexes.vtu"}}) {
    SCOPED_TRACE(x);
    EXPECT_FALSE(is_time_series(xdmf(x)));
    EXPECT_TRUE(is_mesh_dataset(xdmf(x)));
    const TetMesh a = read_tet_mesh(xdmf(x)), b = read_tet_mesh(xdmf(v));
    EXPECT_EQ(a.tets.size(), b.tets.size());
    EXPECT_EQ(a.positions.size(), b.positions.size());
    EXPECT_DOUBLE_EQ(a.scalar_max, b.scalar_max);
  }
}

TEST(Xdmf, BadFilesNameTheFileOrTheDataset) {
  test::expect_input_error([] { read_tet_mesh(xdmf("bad_size.xdmf")); }, {"mixed.h5:/short", "14 values", "17"});
  test::expect_input_error([] { read_tet_mesh(xdmf("bad_type.xdmf")); }, {"mixed.h5:/names", "integers or floats"});
  test::TempDir dir;
  const std::string head = "<?xml version=\"1.0\"?>\n<Xdmf Version=\"3.0\"><Domain>\n";
  dir.write("nofile.xdmf", head +
                               "<Grid Name=\"g\"><Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"2 2 2\"/>"
                               "<Geometry GeometryType=\"ORIGIN_DXDYDZ\"><DataItem Dimensions=\"3\">0 0 0</DataItem>"
                               "<DataItem Dimensions=\"3\">1 1 1</DataItem></Geometry><Attribute Name=\"a\">"
                               "<DataItem Dimensions=\"2 2 2\" Format=\"HDF\">gone.h5:/a</DataItem></Attribute>"
                               "</Grid></Domain></Xdmf>\n");
  test::expect_input_error([&] { read_volume(dir.file("nofile.xdmf")); }, {"gone.h5", "cannot open"});
  dir.write("poly.xdmf", head +
                             "<Grid Name=\"g\"><Topology TopologyType=\"Polyvertex\"/><Geometry "
                             "GeometryType=\"XYZ\"/></Grid></Domain></Xdmf>\n");
  test::expect_input_error([&] { read_volume(dir.file("poly.xdmf")); }, {"poly.xdmf", "offset", "Polyvertex"});
  dir.write("cut.xdmf", head + "<Grid Name=\"g\">");
  test::expect_input_error([&] { read_volume(dir.file("cut.xdmf")); }, {"cut.xdmf", "not well-formed"});
  dir.write("rect.xdmf", head +
                             "<Grid Name=\"g\"><Topology TopologyType=\"3DRectMesh\" Dimensions=\"2 2 3\"/>"
                             "<Geometry GeometryType=\"VXVYVZ\"><DataItem Dimensions=\"3\">0 1 3</DataItem>"
                             "<DataItem Dimensions=\"2\">0 1</DataItem><DataItem Dimensions=\"2\">0 1</DataItem>"
                             "</Geometry></Grid></Domain></Xdmf>\n");
  test::expect_input_error([&] { read_volume(dir.file("rect.xdmf")); }, {"rect.xdmf", "evenly spaced"});
  test::expect_input_error([] { read_xdmf_volume(xdmf("blob.xdmf"), 0, "pressure"); },
                           {"blob.xdmf", "pressure", "density"});
}

}  // namespace
}  // namespace pvr
