#include "pvr/scenes/scene_decoder.hpp"

#include "pvr/scenes/mesh_scene.hpp"
#include "pvr/scenes/volume_scene.hpp"

namespace pvr {

std::unique_ptr<Scene> decode_scene(const std::string& kind, ByteReader& r) {
  if (kind == VolumeScene::kKind) return VolumeScene::decode(r);
  if (kind == MeshScene::kKind) return MeshScene::decode(r);
  return nullptr;
}

}  // namespace pvr
