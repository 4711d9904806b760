#pragma once
// What the pipeline renders, behind one interface (DESIGN: "the pipeline does
// not know what a leaf renders"). The data-reading rank (master or caching rank)
// cuts the scene into one leaf per rendering rank of each cluster and sends each
// its bytes; the rendering rank turns them into a LeafRenderer. The scene's
// knobs travel to every rank in the Configure action (encode, then a
// SceneDecoder on the serving ranks).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pvr/core/bsp_tree.hpp"
#include "pvr/core/frame_job.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/pipeline/leaf_renderer.hpp"
#include "pvr/pipeline/message.hpp"
#include "pvr/pipeline/pipeline_options.hpp"

namespace pvr {

// The partition every rank learns: the grid the trees' boxes are in (voxel
// indices; dims and spacing place it in the world, centred on the origin,
// which is `centre` in the data's own coordinates) and one tree per rendering cluster.
struct ScenePartition {
  glm::ivec3 dims{0};
  glm::dvec3 spacing{1.0};
  glm::dvec3 centre{0.0};  // the grid's centre in the data's coordinates (look-at views are given in those)
  std::vector<BspTree> trees;
  // What a time series' later step must share with the partitioned one to be
  // cut by the same trees (Scene::load_step): a hash of the volume's dims, of a
  // mesh's cells and points.
  std::uint64_t data_key = 0;
};

class Scene {
 public:
  virtual ~Scene() = default;

  // Throws InputError for knobs out of range: the master asks before any rank is configured.
  virtual void validate() const = 0;
  // Its kind and knobs, for Configure.
  virtual std::string kind() const = 0;
  virtual void encode(ByteWriter& w) const = 0;
  // Its knobs' --stats settings ({"balance": ..., ...}).
  virtual nlohmann::json settings_stats() const = 0;

  // On the data-reading rank: reads the data (if not held already) and cuts it
  // into leaves[c] leaves for rendering cluster c. Throws InputError for bad data
  // or a partition that does not fit options.memory_cap_bytes.
  virtual ScenePartition partition(const FrameJob& job, const TransferFunction& tf, const std::vector<int>& leaves,
                                   const PipelineOptions& options) = 0;
  // A time series' later step, on the rank that reads it: reads the step `job`
  // names (its time selection picks one) and makes it what leaf_payload() cuts
  // with the partition `p` that every rank holds. False when the step's data
  // key differs (a mesh whose cells or points changed): the pipeline then
  // partitions again from that step. Throws InputError for bad data, and for a
  // volume step whose dims differ.
  virtual bool load_step(const FrameJob& job, const TransferFunction& tf, const ScenePartition& p,
                         const std::vector<int>& leaves, const PipelineOptions& options) = 0;
  // The bytes rendering rank `leaf` of `cluster` needs; after partition() or load_step().
  virtual std::vector<std::uint8_t> leaf_payload(const ScenePartition& p, int cluster, int leaf) const = 0;
  // Once every leaf is sent: what the data-reading rank may free (a series
  // keeps what cuts its next steps).
  virtual void release_data() {}

  // On a rendering rank: its leaf, from leaf_payload's bytes. `previous`: the
  // leaf of an earlier step of the same partition, if the rank has one (a
  // step may send only what changed).
  virtual std::unique_ptr<LeafRenderer> make_leaf(const std::vector<std::uint8_t>& payload, const TransferFunction& tf,
                                                  const LeafRenderer* previous = nullptr) const = 0;
  // What a rendering rank needs for a leaf, predicted from the tree (the performance model's).
  virtual std::uint64_t leaf_bytes(const BspTree& tree, int leaf) const = 0;
  // What the data-reading rank read (files and bytes) when the data is read in
  // place by the rendering ranks, for --stats; null otherwise.
  virtual nlohmann::json data_reads() const { return nullptr; }
  // Whether its leaves exchange fragments (LeafRenderer::exchanges_fragments):
  // only those can be composited by scanlines (Ma's scheme).
  virtual bool exchanges_fragments() const { return false; }
};

// Builds the scene a Configure action names, from the bytes its encode() wrote.
using SceneDecoder = std::function<std::unique_ptr<Scene>(const std::string& kind, ByteReader& r)>;

}  // namespace pvr
