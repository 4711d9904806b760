// 8- and 16-bit volumes are kept as they are stored: the same images as
// their float copies, in a quarter or half of the memory.
#include <gtest/gtest.h>

#include "pvr/io/image_io.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/ray_caster.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

Volume as_floats(const Volume& v) {
  Volume f;
  f.spacing = v.spacing;
  allocate_volume(f, v.dims, "float copy");
  for (std::size_t i = 0; i < v.voxel_count(); ++i) f.values[i] = v.value(i);
  f.update_range();
  return f;
}

std::vector<RenderSettings> every_mode() {
  std::vector<RenderSettings> out(5);
  out[1].presence = false;
  out[2].classification = Classification::Preintegrated;
  out[3].shading = Shading::Phong;
  out[4].reference = true;
  return out;
}

void expect_same_images(const Volume& stored, const TransferFunction& tf) {
  const Volume floats = as_floats(stored);
  CameraSpec oblique;
  oblique.rotation_axis = {1, 2, 3};
  oblique.rotation_degrees = 130;
  for (const RenderSettings& s : every_mode()) {
    const RayCaster a(stored, tf, s), b(floats, tf, s);
    for (const CameraSpec& view : {CameraSpec{}, oblique}) {
      const ImageDifference d = compare_float(a.render(a.camera(view, 48, 40)), b.render(b.camera(view, 48, 40)));
      EXPECT_EQ(d.max_abs, 0.0) << voxel_type_name(stored.type) << (s.reference ? " reference" : "");
    }
  }
}

TEST(VoxelTypes, NeghipStaysBytesAndRendersAsItsFloats) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  ASSERT_EQ(v.type, VoxelType::UInt8);
  EXPECT_EQ(v.bytes(), v.voxel_count());
  expect_same_images(v, TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf"));
}

TEST(VoxelTypes, SixteenBitsRenderAsTheirFloats) {
  const Volume bytes = read_volume(test::shared_data("volumes/neghip.slc"));
  Volume v;
  v.spacing = bytes.spacing;
  allocate_volume(v, bytes.dims, "uint16 neghip", VoxelType::UInt16);
  for (std::size_t i = 0; i < v.voxel_count(); ++i) v.values_u16[i] = std::uint16_t(bytes.values_u8[i] * 257);
  v.update_range();
  EXPECT_EQ(v.bytes(), 2 * v.voxel_count());
  EXPECT_EQ(v.max_value, 255.0f * 257);
  expect_same_images(v, TransferFunction::parse_list("{2570 0.1 0.2 0.9 0} {23130 0.2 0.9 0.4 0.08} {51400 1 0.3 0.1 0.5}"));
}

// The memory target: neghip at supervoxel size 4 in at most 1.3 bytes a voxel
// (the voxels, the supervoxel grid and the transfer table).
TEST(VoxelTypes, NeghipTakesUnderOnePointThreeBytesAVoxel) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf");
  const RayCaster caster(v, tf, RenderSettings{});
  const double per_voxel = double(v.bytes() + caster.bytes()) / double(v.voxel_count());
  EXPECT_LE(per_voxel, 1.3);
  std::printf("[memory] neghip uint8, k = 4: %.3f bytes a voxel\n", per_voxel);
}

TEST(VoxelTypes, BlocksKeepTheirType) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const VolumeBlock block = VolumeBlock::for_region(v.dims, {10, 20, 5}, {40, 50, 30});
  const Volume b = extract_block(v, block);
  ASSERT_EQ(b.type, VoxelType::UInt8);
  for (int z = 0; z < b.dims.z; ++z)
    for (int y = 0; y < b.dims.y; ++y)
      for (int x = 0; x < b.dims.x; ++x)
        ASSERT_EQ(b.at(x, y, z), v.at(x + block.offset.x, y + block.offset.y, z + block.offset.z));
}

}  // namespace
}  // namespace pvr
