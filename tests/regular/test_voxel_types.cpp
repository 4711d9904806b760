// 8- and 16-bit volumes are kept as they are stored: the same images as
// their float copies, in a quarter or half of the memory.
#include <gtest/gtest.h>

#include "pvr/core/error.hpp"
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

std::vector<VolumeRenderSettings> every_mode() {
  std::vector<VolumeRenderSettings> out(5);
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
  for (const VolumeRenderSettings& s : every_mode()) {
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
  expect_same_images(
      v, TransferFunction::parse_list("{2570 0.1 0.2 0.9 0} {23130 0.2 0.9 0.4 0.08} {51400 1 0.3 0.1 0.5}"));
}

// The memory target: neghip at supervoxel size 4 in at most 1.3 bytes a voxel
// (the voxels, the supervoxel grid and the transfer table).
TEST(VoxelTypes, NeghipTakesUnderOnePointThreeBytesAVoxel) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf");
  const RayCaster caster(v, tf, VolumeRenderSettings{});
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

// --voxels u16: a float volume sampled from its 16-bit copy renders as the
// floats do, far inside the fast modes' bounds, in every mode the copy is for;
// the reference ignores the knob, and the copy's bytes are counted.
TEST(VoxelTypes, SixteenBitCopyOfFloatsRendersAsTheFloats) {
  const Volume v = read_volume("gen:blobs:64");
  ASSERT_EQ(v.type, VoxelType::Float32);
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/blobs.tf");
  CameraSpec oblique;
  oblique.rotation_axis = {1, 2, 3};
  oblique.rotation_degrees = 130;
  for (const VolumeRenderSettings& s : every_mode()) {
    VolumeRenderSettings q = s;
    q.voxels = VoxelPrecision::UInt16;
    const RayCaster floats(v, tf, s), copy(v, tf, q);
    const std::string what = std::string(s.reference ? "reference" : "") + (s.presence ? "" : " naive") +
                             (s.classification == Classification::Preintegrated ? " preintegrated" : "") +
                             (s.shading == Shading::Phong ? " phong" : "");
    EXPECT_EQ(copy.bytes(), floats.bytes() + (s.reference ? 0 : 2 * v.voxel_count())) << what;
    for (const CameraSpec& view : {CameraSpec{}, oblique}) {
      const Image a = floats.render(floats.camera(view, 64, 56)), b = copy.render(copy.camera(view, 64, 56));
      const ImageDifference d = compare_rgb8(a, b);
      if (s.reference) {
        EXPECT_EQ(compare_float(a, b).max_abs, 0.0) << what;
      } else {
        EXPECT_LE(d.max_abs, 1.0 / 255 + 1e-9) << what;
        EXPECT_LE(d.rms, 0.05 / 255) << what;
      }
      EXPECT_GT(compare_rgb8(a, Image(64, 56)).rms, 10.0 / 255) << what << ": the view shows the blobs";
    }
  }
}

TEST(VoxelTypes, SixteenBitCopyLeavesByteVolumesAsTheyAre) {
  const Volume v = read_volume(test::shared_data("volumes/neghip.slc"));
  const TransferFunction tf = TransferFunction::read_file(std::string(PVR_SOURCE_DIR) + "/data/tf/neghip.tf");
  VolumeRenderSettings q;
  q.voxels = VoxelPrecision::UInt16;
  const RayCaster stored(v, tf, VolumeRenderSettings{}), copy(v, tf, q);
  EXPECT_EQ(copy.bytes(), stored.bytes());
  EXPECT_EQ(compare_float(stored.render(stored.camera({}, 48, 40)), copy.render(copy.camera({}, 48, 40))).max_abs, 0.0);
}

// A range a million wide leaves a quantum of 15: a transfer function with
// features a unit apart is refused, not rendered in steps.
TEST(VoxelTypes, SixteenBitCopyRefusesFeaturesFinerThanItsSteps) {
  Volume v;
  allocate_volume(v, {8, 8, 8}, "wide range");
  for (std::size_t i = 0; i < v.voxel_count(); ++i) v.values[i] = float(i % 2) * 1e6f;
  v.update_range();
  const TransferFunction fine = TransferFunction::parse_list("{10 1 1 1 0} {11 1 1 1 1}");
  VolumeRenderSettings q;
  q.voxels = VoxelPrecision::UInt16;
  try {
    const RayCaster caster(v, fine, q);
    ADD_FAILURE() << "a 16-bit copy with a quantum of 15 was made for points 1 apart";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("--voxels u16"), std::string::npos) << message;
    EXPECT_NE(message.find("use --voxels stored"), std::string::npos) << message;
  }
  const TransferFunction coarse = TransferFunction::parse_list("{0 1 1 1 0} {1e6 1 1 1 1}");
  EXPECT_NO_THROW({ const RayCaster caster(v, coarse, q); });
}

}  // namespace
}  // namespace pvr
