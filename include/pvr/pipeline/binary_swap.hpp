#pragma once
// --compositing binary-swap (Ma et al. 1994, as IceT's bswap): every rendering
// rank composites, and no compositing cluster is needed. Walking the BSP tree up,
// the two subtrees of a node hold the same pieces of the cluster's band (rows,
// halved level by level): matching ranks swap halves of their piece and each
// composites its half, in the node's visibility order. Where the subtrees hold
// different numbers of pieces (BSP trees of any leaf count split n/2 : n - n/2),
// the side with fewer sends its pieces, cut to the other side's, and drops out
// (IceT folds non-powers of two the same way). The ranks left at the root send
// their pieces to the collector. The master's frame window bounds what is buffered.
#include <deque>
#include <map>
#include <vector>

#include "pvr/core/bsp_tree.hpp"
#include "pvr/pipeline/compositing_strategy.hpp"
#include "pvr/pipeline/pipeline_context.hpp"

namespace pvr {

// One rank's step at one internal node of the tree.
struct SwapStep {
  enum class Kind { Exchange, SendAway, Receive };
  Kind kind = Kind::Exchange;
  int node = 0;                                  // the BSP node composited at
  bool lower_side = false;                       // this rank's leaves are under children[0]
  int peer = -1;                                 // Exchange, Receive: the leaf whose piece comes in
  PixelRect keep;                                // Exchange, Receive: the rows held afterwards
  std::vector<std::pair<int, PixelRect>> sends;  // Exchange, SendAway: (leaf, rows) sent
};

struct SwapSchedule {
  std::vector<SwapStep> steps;  // leaf to root
  bool to_collector = false;    // still holds a piece at the root
  PixelRect piece;              // that piece
};

// Each leaf's schedule (by leaf number) for a tree compositing into `band`.
std::vector<SwapSchedule> binary_swap_schedule(const BspTree& tree, PixelRect band);
// Pieces the collector gets of the band per frame (a power of two, at most the leaves).
int binary_swap_pieces(const BspTree& tree);

class BinarySwap : public CompositingStrategy {
 public:
  BinarySwap(PipelineContext& ctx, int cluster, int leaf);

  bool accepts_leaf_image() const override { return frames_.size() < 2; }  // render ahead by one frame
  void on_leaf_image(std::uint32_t frame, SubImage part) override;
  void on_subimage(const std::vector<std::uint8_t>& bytes) override;
  void on_token(int cluster, int node, int count) override;
  bool step() override;
  nlohmann::json report() const override;

 private:
  struct FrameState {
    std::uint32_t frame = 0;
    SubImage image;
    std::size_t step = 0;
    bool sent = false;  // this step's pieces are out
  };
  bool advance(FrameState& f);  // one send or composite; false when waiting
  int rank_of(int leaf) const;
  PipelineContext& ctx_;
  int cluster_, leaf_;
  SwapSchedule schedule_;
  std::deque<FrameState> frames_;                              // in frame order
  std::map<std::pair<std::uint32_t, int>, SubImage> arrived_;  // (frame, node) -> piece
  nlohmann::json records_ = nlohmann::json::array();
  std::uint64_t buffer_bytes_ = 0, buffer_bytes_peak_ = 0;
};

}  // namespace pvr
