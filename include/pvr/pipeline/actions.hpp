#pragma once
// The action table (Figure 41's "virtual microcode"): the master sends an
// action id and its arguments to every rank, and each rank dispatches it
// through the one table in actions.cpp. Adding an action touches that file.
#include <cstdint>
#include <vector>

#include <memory>
#include <string>

#include "pvr/core/frame_job.hpp"
#include "pvr/pipeline/message.hpp"
#include "pvr/pipeline/pipeline_options.hpp"
#include "pvr/pipeline/scene.hpp"

namespace pvr {

enum class ActionId : std::uint32_t {
  Configure = 1,  // job and cluster options: every rank (re)builds its role
  Load = 2,       // the caching rank reads and scatters the data
  Render = 3,     // frame number and angle
  Finish = 4,     // every rank sends its performance record to the master
  Quit = 5,
  // A new rotation (and RENDER request id) for the configuration as it stands:
  // the ranks keep their data and roles' set-up, only per-frame state restarts.
  Reframe = 6,
};

class ServingRank;

// Runs the action in `bytes` (id, then arguments) on a serving rank.
void dispatch_action(ServingRank& rank, const std::vector<std::uint8_t>& bytes);

std::vector<std::uint8_t> encode_action(ActionId id, const std::vector<std::uint8_t>& args = {});
std::vector<std::uint8_t> encode_configure(const FrameJob& job, const std::string& tf_text, const Scene& scene,
                                           const PipelineOptions& options);
// A frame's view in a Render action (the master computes it: frame_view).
void put_view(ByteWriter& w, const CameraSpec& view);
CameraSpec get_view(ByteReader& r);

std::vector<std::uint8_t> encode_reframe(std::uint32_t generation, const Rotation& rotation,
                                         std::uint32_t image_request_id);
void decode_reframe(ByteReader& r, std::uint32_t& generation, Rotation& rotation, std::uint32_t& image_request_id);
// Fills job, tf_text and options, and returns the scene `decode` builds.
std::unique_ptr<Scene> decode_configure(ByteReader& r, const SceneDecoder& decode, FrameJob& job, std::string& tf_text,
                                        PipelineOptions& options);

}  // namespace pvr
