#pragma once
// Every kind of scene the pipeline can be configured with, by the name its
// Configure action carries (the SceneDecoder serving ranks are given).
#include <memory>
#include <string>

#include "pvr/pipeline/scene.hpp"

namespace pvr {

// Null for a kind this build does not know.
std::unique_ptr<Scene> decode_scene(const std::string& kind, ByteReader& r);

}  // namespace pvr
