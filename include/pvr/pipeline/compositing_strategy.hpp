#pragma once
// How a rendering cluster's leaf sub-images become its band of the frame, after
// IceT's strategies (src/strategies/*.c behind select.c): each strategy is its
// own file behind this interface, chosen by --compositing.
//
//   tree         the BSP-shaped tree of section 3.3 on compositing ranks (or the
//                collector), pipelined, virtualised, with token flow control
//   binary-swap  every rendering rank composites: sibling subtrees swap halves
//                of their rows at each level of the BSP tree; no compositing cluster
//   scanlines    Ma's scheme for leaves that exchange fragments (meshes' stencils,
//                section 5.2): each rendering rank owns a block of whole scanlines,
//                gets every fragment on them, depth-sorts and composites them; the
//                result is final and goes to the collector (no tree)
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pvr/core/enum_names.hpp"
#include "pvr/core/sub_image.hpp"
#include "pvr/pipeline/leaf_renderer.hpp"

namespace pvr {

enum class Compositing { Tree, BinarySwap, Scanlines };
inline constexpr EnumNames<Compositing, 3> kCompositingNames{
    "compositing",
    {{{Compositing::Tree, "tree"}, {Compositing::BinarySwap, "binary-swap"}, {Compositing::Scanlines, "scanlines"}}}};
std::string to_string(Compositing c);

struct PipelineContext;

// One rank's part in compositing (a renderer's, a compositing rank's, the collector's).
class CompositingStrategy {
 public:
  virtual ~CompositingStrategy() = default;
  // A rendering rank's own leaf image of a frame, handed over once accepted.
  virtual bool accepts_leaf_image() const = 0;
  virtual void on_leaf_image(std::uint32_t frame, SubImage part) = 0;
  // Sub-images and tokens from other ranks.
  virtual void on_subimage(const std::vector<std::uint8_t>& bytes) = 0;
  virtual void on_token(int cluster, int node, int count) = 0;
  // Composites and sends what it can; false when it must wait.
  virtual bool step() = 0;
  // {"frames": [{"composite_seconds", ...}], "memory_bytes": {...}}, or null when it did none.
  virtual nlohmann::json report() const = 0;
};

// What a strategy decides beyond its own file, one row a strategy
// (compositing_strategy.cpp): the layout, the master, the renderers and the
// collector ask it, so a new strategy is its file plus its row.
struct CompositingTraits {
  Compositing strategy;
  // Compositing clusters (or the collector) composite the renderers' images;
  // false: the rendering ranks composite among themselves (no --cluster c).
  bool uses_compositing_ranks;
  // Only scenes whose leaves exchange fragments can be composited so (meshes).
  bool needs_fragments;
  // Where fragment-exchanging leaves send their fragments.
  FragmentRouting routing;
  // The collector owes the band's sender a token for each piece it takes (the tree's flow control).
  bool collector_returns_tokens;
  // This rank's part, once the trees are known; null for none.
  std::unique_ptr<CompositingStrategy> (*make)(PipelineContext& ctx);
  // What the collector gets of cluster c per frame: pieces of its band.
  int (*band_pieces)(const PipelineContext& ctx, int cluster);
};
const CompositingTraits& compositing_traits(Compositing c);

// This rank's part under ctx.options.compositing, once the trees are known; null for none.
std::unique_ptr<CompositingStrategy> make_compositing_strategy(PipelineContext& ctx);
// What the collector gets of cluster c per frame: pieces of its band, and whether it
// owes the tree's root a token for each.
int band_pieces(const PipelineContext& ctx, int cluster);
bool collector_returns_tokens(const PipelineContext& ctx);
// Scanlines: the rows of `band` that leaf `leaf` of `leaves` owns (contiguous blocks, by row count).
PixelRect scanline_owner_rows(PixelRect band, int leaf, int leaves);
// The part of `rows` (a piece of `band`) whose fragments leaf `leaf` merges:
// all of it by region, its own scanlines by scanline (an empty rectangle at
// rows.y0 when it owns none of them). Senders and receivers agree on it.
PixelRect fragment_rows(PixelRect band, PixelRect rows, FragmentRouting routing, int leaf, int leaves);

}  // namespace pvr
