// The pipeline's own messages (master to serving ranks): an enumerator outside
// its type's values is refused with where it was and what was expected, not
// cast into a value no switch handles.
#include <gtest/gtest.h>

#include <cstring>

#include "pvr/pipeline/message.hpp"
#include "pvr/scenes/mesh_scene.hpp"
#include "pvr/scenes/scene_decoder.hpp"
#include "pvr/scenes/volume_scene.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

void put_int32_at(std::vector<std::uint8_t>& bytes, std::size_t at, std::int32_t v) {
  ASSERT_LE(at + sizeof v, bytes.size());
  std::memcpy(bytes.data() + at, &v, sizeof v);
}

TEST(PipelineMessages, EnumeratorsAreCheckedAgainstTheirRange) {
  for (const std::int32_t v : {0, 1, 2}) {
    ByteWriter w;
    w.put<std::int32_t>(v);
    ByteReader r(w.bytes());
    EXPECT_EQ(r.get_enum(kShadingNames), Shading(v));
  }
  for (const std::int32_t v : {-1, 3, 1 << 30}) {
    ByteWriter w;
    w.put<double>(1.5).put<std::int32_t>(v);
    ByteReader r(w.bytes());
    r.get<double>();
    test::expect_error_of<Error>([&] { r.get_enum(kShadingNames); }, {"malformed pipeline message", "shading at byte 8",
                                                                      "is " + std::to_string(v), "expected 0 to 2"});
  }
}

TEST(PipelineMessages, ScenesRefuseAnOutOfRangeSetting) {
  {
    ByteWriter w;
    VolumeScene(VolumeSceneSettings{}).encode(w);
    // step (8 bytes), presence (1), supervoxel (4), exponential model (4), ert (8), then the shading.
    put_int32_at(w.bytes(), 25, 7);
    ByteReader r(w.bytes());
    test::expect_error_of<Error>([&] { decode_scene(VolumeScene::kKind, r); },
                                 {"shading at byte 25 is 7", "expected 0 to 2"});
  }
  {
    ByteWriter w;
    VolumeScene(VolumeSceneSettings{}).encode(w);
    // ... the shading (4), reference (1), classification (4), ray packets (1), then the voxels.
    put_int32_at(w.bytes(), 35, 2);
    ByteReader r(w.bytes());
    test::expect_error_of<Error>([&] { decode_scene(VolumeScene::kKind, r); },
                                 {"voxel precision at byte 35 is 2", "expected 0 to 1"});
  }
  {
    const MeshSceneSettings settings;
    ByteWriter w;
    MeshScene(settings).encode(w);
    // The Q file's and the field's names (each a length of 8 bytes and its
    // characters), the stride (4), integration (4), depth order (4), then the slice update.
    const std::size_t at = 8 + settings.source.q_file.size() + 8 + settings.source.field.size() + 4 + 4 + 4;
    put_int32_at(w.bytes(), at, 3);
    ByteReader r(w.bytes());
    test::expect_error_of<Error>([&] { decode_scene(MeshScene::kKind, r); },
                                 {"slice update at byte " + std::to_string(at) + " is 3", "expected 0 to 2"});
  }
  {
    ByteWriter w;
    MeshScene(MeshSceneSettings{}).encode(w);
    ByteReader r(w.bytes());
    EXPECT_NE(decode_scene(MeshScene::kKind, r), nullptr);  // the unmodified message decodes
  }
}

}  // namespace
}  // namespace pvr
