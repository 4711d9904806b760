#pragma once
// Every rank but the master: an event loop that dispatches actions and the
// pipeline's messages to whichever roles the current configuration gives it.
#include <tuple>

#include "pvr/pipeline/roles.hpp"

namespace pvr {

class ServingRank {
 public:
  // `decode` builds each configuration's scene from the Configure action.
  ServingRank(int rank, SceneDecoder decode);
  void run();  // until the master's Quit

  // Action handlers (see actions.cpp).
  void configure(ByteReader& args);
  void load(ByteReader& args);
  void render(ByteReader& args);
  void finish(ByteReader& args);
  void quit(ByteReader& args);
  void reframe(ByteReader& args);

 private:
  void handle(const MPI_Status& status);
  void deliver(int kind, const std::vector<std::uint8_t>& bytes);
  void replay_early_messages();
  enum class Fate { Deliver, Wait, Drop };
  Fate fate_of(int tag) const;  // what to do with a pipeline message now
  bool step();
  void on_trees(const std::vector<std::uint8_t>& bytes);
  void start_frame(std::uint32_t frame, const CameraSpec& view, std::uint32_t slot);

  PipelineContext ctx_;
  SceneDecoder decode_scene_;
  std::unique_ptr<RendererRole> renderer_;
  std::unique_ptr<CompositingStrategy> compositing_;  // this rank's part, once the trees are known
  std::unique_ptr<CollectorRole> collector_;
  std::unique_ptr<StepReader> reader_;  // a caching rank's steps of a series to read and send
  bool running_ = true;
  // Render actions that overtook the data (the caching rank's trees come from another sender).
  std::vector<std::tuple<std::uint32_t, CameraSpec, std::uint32_t>> early_frames_;  // frame, view, slot
  // Pipeline messages that overtook the trees (they come from other senders).
  std::vector<std::pair<int, std::vector<std::uint8_t>>> early_messages_;
};

}  // namespace pvr
