#pragma once
// Rank 0: configures the other ranks, has the data loaded, requests frames
// under flow control, and gathers the performance records.
#include <nlohmann/json.hpp>

#include "pvr/pipeline/actions.hpp"
#include "pvr/pipeline/pipeline_context.hpp"

namespace pvr {

class Master {
 public:
  Master();
  // A scene that already holds its data (pvr serve reads it before configuring,
  // so a bad dataset is a reply, not a dead job) is partitioned from it.
  void configure(const FrameJob& job, std::shared_ptr<Scene> scene, const PipelineOptions& options);
  void load();
  // The configuration as it stands with a new rotation (and image request id):
  // no Configure and no Load, the ranks keep their data. Then render().
  void reframe(const Rotation& rotation, std::uint32_t image_request_id);
  nlohmann::json render();  // every frame of the job's rotation; per-frame timings
  nlohmann::json finish();  // every rank's performance record
  void quit();

  const PipelineContext& context() const { return ctx_; }

 private:
  void send_action(ActionId id, const std::vector<std::uint8_t>& args = {});
  PipelineContext ctx_;
  int world_ = 0;
  double load_seconds_ = 0;
};

}  // namespace pvr
