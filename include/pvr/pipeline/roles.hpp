#pragma once
// The rank roles of the pipeline below the master.
#include <deque>
#include <map>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "pvr/core/sub_image.hpp"
#include "pvr/pipeline/compositing_strategy.hpp"
#include "pvr/pipeline/leaf_renderer.hpp"
#include "pvr/pipeline/pipeline_context.hpp"

namespace pvr {

// Tokens are returned once this many are owed (lazily), at least one (tree compositing).
inline int lazy_token_batch(int tokens) { return std::max(1, (tokens + 1) / 2); }

// Has the scene read and partitioned for every rendering cluster, and sends the
// trees to every rank and each leaf's bytes to its renderer (the master's or
// the first caching rank's job); a series: its first step (slot 0).
void load_and_scatter(PipelineContext& ctx);
// A series' later step, by the rank that reads it (RankLayout::reader_of): read
// and cut with the partition every rank holds, each leaf sent to its renderer.
// False when the step cannot keep the partition (Scene::load_step): it tells
// the master, which partitions again from that step.
bool scatter_step(PipelineContext& ctx, std::uint32_t slot);
// What a data-reading rank reads ahead: the slots that are its own, in order, up
// to a limit the frames requested move on (RankLayout::reader_of, read_ahead).
// The depth is bounded by the memory limit (--max-memory): a renderer holds up
// to depth + 1 steps' leaves, each as large as the trees predict.
class StepReader {
 public:
  StepReader(const PipelineContext& ctx, int rank);
  // The next slot to read while it is within `limit`, or nullopt; a failed step ends the reading.
  std::optional<std::uint32_t> next(std::uint32_t limit) const;
  void done(std::uint32_t slot, bool kept, double seconds);
  void raise_limit(std::uint32_t frame_requested);
  std::uint32_t limit() const { return requested_ + depth(); }
  bool stopped() const { return stopped_; }
  nlohmann::json report() const;

 private:
  // The read-ahead the memory limit allows, once the trees tell a leaf's size.
  std::uint32_t depth() const;
  const PipelineContext& ctx_;
  std::vector<std::uint32_t> mine_;  // the slots this rank reads
  std::size_t next_ = 0;
  std::uint32_t requested_ = 0, read_ahead_ = 0;
  bool stopped_ = false;
  nlohmann::json read_ = nlohmann::json::array();
};

// A rendering rank: one BSP leaf of one rendering cluster, whatever the scene's leaves are.
class RendererRole {
 public:
  RendererRole(PipelineContext& ctx, int cluster, int leaf);
  // A step's leaf (its slot first): kept until the frames of its slot come.
  void on_block(const std::vector<std::uint8_t>& bytes);
  void on_render(std::uint32_t frame, std::uint32_t slot);
  // Another leaf's fragments in this leaf's region (LeafRenderer::exchanges_fragments).
  void on_fragment(const std::vector<std::uint8_t>& bytes);
  // Renders the next frame when `compositing` takes its image; false when it must wait.
  bool step(CompositingStrategy& compositing);
  nlohmann::json report() const;
  void restart();  // a new rotation (Reframe): per-frame state and records go, the leaf stays

 private:
  SubImage render(std::uint32_t frame);
  // Fragment-exchanging leaves, one step: merge a piece of rows whose
  // fragments have all come, hand a merged frame to the strategy, or render
  // and send the next piece.
  bool step_exchange(CompositingStrategy& compositing);
  bool merge_a_complete_piece();
  void render_piece(std::uint32_t frame, int piece);
  int pieces() const;  // pieces of rows a band's fragments go in
  PixelRect piece_rows(int piece) const;
  FragmentRouting routing() const;
  // The leaf frame `frame` renders, built from its slot's payload when first
  // needed; null while that payload has not come.
  const LeafRenderer* leaf_for(std::uint32_t frame);
  // Frees the leaves of slots no frame here still needs.
  void drop_finished_leaves();
  PipelineContext& ctx_;
  int cluster_, leaf_;
  std::map<std::uint32_t, std::vector<std::uint8_t>> payloads_;            // slot -> its leaf's bytes, not yet built
  std::map<std::uint32_t, std::unique_ptr<LeafRenderer>> leaf_renderers_;  // slot -> its leaf
  const LeafRenderer* latest_ = nullptr;                                   // the last leaf built (for reports)
  std::map<std::uint32_t, std::uint32_t> frame_slots_;                     // frames announced -> their slot
  std::size_t leaves_built_ = 0, leaves_held_peak_ = 0;
  std::uint64_t leaf_bytes_received_ = 0;
  std::deque<std::uint32_t> pending_;
  struct Piece {
    std::vector<std::vector<std::uint8_t>> parts;  // per leaf
    std::vector<std::uint8_t> arrived;             // per leaf
    int count = 0;
    bool merged = false;
  };
  struct Exchange {
    std::vector<Piece> pieces;
    SubImage image;  // the merged pieces so far
    int merged = 0;
  };
  std::map<std::uint32_t, Exchange> exchanges_;         // frames with fragments here
  std::deque<std::uint32_t> rendered_;                  // frames this rank renders or rendered, not yet handed on
  int next_piece_ = 0;                                  // of rendered_.back()
  std::map<std::uint32_t, std::size_t> frame_records_;  // frame -> its entry in frames_
  nlohmann::json frames_ = nlohmann::json::array();
  std::uint64_t image_bytes_peak_ = 0;
};

// The collector: assembles bands into frames, in order; RLE-encodes them;
// writes PNGs or discards them; tells the master each frame is done.
class CollectorRole {
 public:
  explicit CollectorRole(PipelineContext& ctx) : ctx_(ctx) {}
  void on_band(const std::vector<std::uint8_t>& bytes);
  bool step();
  nlohmann::json report() const;

 private:
  struct Frame {
    std::vector<std::uint8_t> rgb;
    int bands = 0;
  };
  PipelineContext& ctx_;
  // Pieces of a frame of each group: every rendering cluster of the group sends its band in pieces.
  int pieces_expected(int group);
  std::map<std::uint32_t, Frame> frames_;
  std::vector<int> pieces_per_group_;
  std::uint32_t next_ = 0;
  std::map<int, int> owed_;  // tokens owed to each cluster's root
  std::uint64_t raw_bytes_ = 0, rle_bytes_ = 0;
  nlohmann::json written_ = nlohmann::json::array();
};

// SubImage <-> message bytes.
std::vector<std::uint8_t> encode_subimage(std::uint32_t frame, int cluster, int node, const SubImage& image);
struct SubImageMessage {
  std::uint32_t frame = 0;
  int cluster = 0, node = 0;  // node: a valid node of the cluster's tree
  SubImage image;             // inside the image
};
// Checks every field against the configuration before it allocates.
SubImageMessage decode_subimage(const std::vector<std::uint8_t>& bytes, const PipelineContext& ctx);
std::vector<std::uint8_t> encode_band(std::uint32_t frame, int cluster, const SubImage& image);
// Fragments of piece `piece` of `frame` from leaf `from` of `cluster` <-> message bytes.
std::vector<std::uint8_t> encode_fragment(std::uint32_t frame, int cluster, int from, int piece,
                                          const std::vector<std::uint8_t>& part);

}  // namespace pvr
