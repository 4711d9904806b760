#pragma once
// Rank 0: configures the other ranks, has the data loaded, requests frames
// under flow control, and gathers the performance records.
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "pvr/pipeline/actions.hpp"
#include "pvr/pipeline/pipeline_context.hpp"
#include "pvr/pipeline/roles.hpp"

namespace pvr {

class Master {
 public:
  Master();
  // A scene that already holds its data (pvr serve reads it before configuring,
  // so a bad dataset is a reply, not a dead job) is partitioned from it.
  void configure(const FrameJob& job, std::shared_ptr<Scene> scene, const PipelineOptions& options);
  void load();
  // The configuration as it stands with a new animation (the job's rotation,
  // camera path and translation) and image request id: no Configure and no
  // Load, the ranks keep their data. Then render().
  void reframe(const FrameJob& job, std::uint32_t image_request_id);
  // Every frame of the job's rotation (a series: one a step); per-frame timings.
  // A series' step that cannot keep the partition ends it early: the timings
  // then say "stopped_at_frame", where the caller configures again.
  nlohmann::json render();
  nlohmann::json finish();  // every rank's performance record
  void quit();

  const PipelineContext& context() const { return ctx_; }

 private:
  void send_action(ActionId id, const std::vector<std::uint8_t>& args = {});
  // Without caching ranks the master reads a series' steps, within the read-ahead.
  void read_steps();
  // A message to the master while frames render: a frame done (true), or a
  // step that needs a new partition, or an earlier configuration's leftover.
  bool take_message(const MPI_Status& status, std::uint64_t& raw, std::uint64_t& rle, std::uint32_t& frame);
  PipelineContext ctx_;
  std::unique_ptr<StepReader> reader_;      // the master's steps to read (no caching ranks)
  std::optional<std::uint32_t> stop_slot_;  // the first step that needs a new partition
  int world_ = 0;
  double load_seconds_ = 0;
};

}  // namespace pvr
