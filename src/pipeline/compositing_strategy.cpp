// Which compositing strategy a rank plays, and what the collector expects of it
// (the one place that knows them all, as IceT's select.c).
#include "pvr/pipeline/compositing_strategy.hpp"

#include "pvr/core/error.hpp"
#include "pvr/pipeline/binary_swap.hpp"
#include "pvr/pipeline/cluster_layout.hpp"
#include "pvr/pipeline/pipeline_context.hpp"
#include "pvr/pipeline/scanline_compositing.hpp"
#include "pvr/pipeline/tree_compositing.hpp"

namespace pvr {

std::string to_string(Compositing c) { return kCompositingNames.name(c); }

namespace {

// The rendering rank's cluster and leaf, or -1s for another rank.
std::pair<int, int> rendering_leaf(const PipelineContext& ctx) {
  for (std::size_t c = 0; c < ctx.layout.render.size(); ++c) {
    const auto& ranks = ctx.layout.render[c].ranks;
    for (std::size_t l = 0; l < ranks.size(); ++l)
      if (ranks[l] == ctx.rank) return {int(c), int(l)};
  }
  return {-1, -1};
}

std::unique_ptr<CompositingStrategy> make_tree(PipelineContext& ctx) { return std::make_unique<TreeCompositing>(ctx); }

std::unique_ptr<CompositingStrategy> make_binary_swap(PipelineContext& ctx) {
  const auto [cluster, leaf] = rendering_leaf(ctx);
  if (cluster < 0) return nullptr;  // only rendering ranks composite
  return std::make_unique<BinarySwap>(ctx, cluster, leaf);
}

std::unique_ptr<CompositingStrategy> make_scanlines(PipelineContext& ctx) {
  const auto [cluster, leaf] = rendering_leaf(ctx);
  if (cluster < 0) return nullptr;
  return std::make_unique<ScanlineCompositing>(ctx, cluster);
}

int one_piece(const PipelineContext&, int) { return 1; }
int a_piece_a_renderer(const PipelineContext& ctx, int cluster) {
  return int(ctx.layout.render[std::size_t(cluster)].ranks.size());
}
int swap_pieces(const PipelineContext& ctx, int cluster) { return binary_swap_pieces(ctx.trees[std::size_t(cluster)]); }

// The one table: a row a strategy.
const CompositingTraits kTraits[] = {
    {Compositing::Tree, true, false, FragmentRouting::ByRegion, true, make_tree, one_piece},
    {Compositing::BinarySwap, false, false, FragmentRouting::ByRegion, false, make_binary_swap, swap_pieces},
    {Compositing::Scanlines, false, true, FragmentRouting::ByScanline, false, make_scanlines, a_piece_a_renderer},
};

}  // namespace

const CompositingTraits& compositing_traits(Compositing c) {
  for (const CompositingTraits& t : kTraits)
    if (t.strategy == c) return t;
  PVR_CHECK(false, "no traits for compositing strategy " + to_string(c));
  return kTraits[0];
}

std::unique_ptr<CompositingStrategy> make_compositing_strategy(PipelineContext& ctx) {
  return compositing_traits(ctx.options.compositing).make(ctx);
}

int band_pieces(const PipelineContext& ctx, int cluster) {
  return compositing_traits(ctx.options.compositing).band_pieces(ctx, cluster);
}

PixelRect scanline_owner_rows(PixelRect band, int leaf, int leaves) {
  return {band.x0, band.y0 + band_row_begin(leaf, leaves, band.height()), band.x1,
          band.y0 + band_row_begin(leaf + 1, leaves, band.height())};
}

PixelRect fragment_rows(PixelRect band, PixelRect rows, FragmentRouting routing, int leaf, int leaves) {
  if (routing == FragmentRouting::ByRegion) return rows;
  const PixelRect own = scanline_owner_rows(band, leaf, leaves).intersect(rows);
  return own.height() > 0 ? own : PixelRect{rows.x0, rows.y0, rows.x1, rows.y0};
}

bool collector_returns_tokens(const PipelineContext& ctx) {
  return compositing_traits(ctx.options.compositing).collector_returns_tokens;
}

}  // namespace pvr
