#pragma once
// What every rank knows about the current configuration, and how it sends.
#include <mpi.h>

#include <deque>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "pvr/core/bsp_tree.hpp"
#include "pvr/core/camera.hpp"
#include "pvr/core/frame_job.hpp"
#include "pvr/core/image.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/io/series_plan.hpp"
#include "pvr/pipeline/cluster_layout.hpp"
#include "pvr/pipeline/message.hpp"
#include "pvr/pipeline/pipeline_options.hpp"
#include "pvr/pipeline/scene.hpp"

namespace pvr {

// Non-blocking sends whose buffers live until MPI is done with them.
class Outbox {
 public:
  void send(int dest, int tag, std::vector<std::uint8_t> bytes);
  void poll();   // frees completed sends
  void drain();  // waits for every send
  std::uint64_t bytes_sent() const { return bytes_sent_; }
  ~Outbox() { drain(); }

 private:
  struct Pending {
    std::vector<std::uint8_t> bytes;
    MPI_Request request;
  };
  std::list<Pending> pending_;
  std::uint64_t bytes_sent_ = 0;
};

// Receives the message MPI_Probe found.
std::vector<std::uint8_t> receive(const MPI_Status& status);

struct PipelineContext {
  int rank = 0;
  std::uint32_t generation = 0;  // of the current configuration, 1 and up (see make_tag)
  FrameJob job;
  std::shared_ptr<Scene> scene;  // what the leaves render
  PipelineOptions options;
  RankLayout layout;
  std::unique_ptr<TransferFunction> tf;
  // A time series' frames, one a step (the data-reading ranks and the master
  // resolve it from the job); a frame's slot is its index, a static dataset's 0.
  std::optional<SeriesPlan> series;
  // Set once the data is loaded: the whole volume's shape and each render cluster's tree.
  glm::ivec3 dims{0};
  glm::dvec3 spacing{1.0};
  glm::dvec3 centre{0.0};                   // the grid's centre in the data's coordinates
  std::uint64_t data_key = 0;               // ScenePartition::data_key
  std::vector<BspTree> trees;               // per render cluster
  std::vector<std::vector<int>> bfs_index;  // per cluster: node -> breadth-first index among internal nodes
  std::map<std::uint32_t, Camera> cameras;  // frames announced and not yet finished
  Outbox outbox;

  bool loaded() const { return !trees.empty(); }
  // The job a data-reading rank reads for slot `slot`: a series' one step.
  FrameJob job_of_slot(std::uint32_t slot) const;
  // The partition every rank holds, as the data-reading ranks cut a series' steps with it.
  ScenePartition partition() const { return {dims, spacing, centre, trees, data_key}; }
  int tag(int kind) const { return make_tag(kind, generation); }
  // Frame f belongs to group f mod G.
  int group_of(std::uint32_t frame) const { return int(frame % std::uint32_t(layout.groups)); }
  // A frame's camera from its view (frame_view, as the Render action carried it).
  Camera make_camera(const CameraSpec& view) const;
  // Rank hosting a tree node: a leaf's renderer, or an internal node's compositor.
  int host_of(int cluster, int node) const;
  // Rows of the image a cluster renders.
  PixelRect band_rect(int cluster) const;
};

// Serialised partition (sent by the data-reading rank to all).
std::vector<std::uint8_t> encode_trees(const ScenePartition& partition);
void decode_trees(const std::vector<std::uint8_t>& bytes, PipelineContext& ctx);

}  // namespace pvr
