#pragma once
// The rank roles of the pipeline below the master.
#include <deque>
#include <map>
#include <memory>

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
// the caching rank's job).
void load_and_scatter(PipelineContext& ctx);

// A rendering rank: one BSP leaf of one rendering cluster, whatever the scene's leaves are.
class RendererRole {
 public:
  RendererRole(PipelineContext& ctx, int cluster, int leaf);
  void on_block(const std::vector<std::uint8_t>& bytes);
  void on_render(std::uint32_t frame);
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
  PipelineContext& ctx_;
  int cluster_, leaf_;
  std::unique_ptr<LeafRenderer> leaf_renderer_;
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
