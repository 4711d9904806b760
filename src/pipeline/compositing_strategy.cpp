// Which compositing strategy a rank plays, and what the collector expects of it
// (the one place that knows them all, as IceT's select.c).
#include "pvr/pipeline/compositing_strategy.hpp"

#include "pvr/core/error.hpp"
#include "pvr/pipeline/cluster_layout.hpp"
#include "pvr/pipeline/binary_swap.hpp"
#include "pvr/pipeline/scanline_compositing.hpp"
#include "pvr/pipeline/tree_compositing.hpp"

namespace pvr {

std::string to_string(Compositing c) { return kCompositingNames.name(c); }

Compositing parse_compositing(const std::string& text) { return kCompositingNames.parse(text, "--compositing"); }

std::unique_ptr<CompositingStrategy> make_compositing_strategy(PipelineContext& ctx) {
  if (ctx.options.compositing == Compositing::Tree) return std::make_unique<TreeCompositing>(ctx);
  for (std::size_t c = 0; c < ctx.layout.render.size(); ++c) {
    const auto& ranks = ctx.layout.render[c].ranks;
    for (std::size_t l = 0; l < ranks.size(); ++l) {
      if (ranks[l] != ctx.rank) continue;
      if (ctx.options.compositing == Compositing::Scanlines) return std::make_unique<ScanlineCompositing>(ctx, int(c));
      return std::make_unique<BinarySwap>(ctx, int(c), int(l));
    }
  }
  return nullptr;  // only rendering ranks composite
}

int band_pieces(const PipelineContext& ctx, int cluster) {
  switch (ctx.options.compositing) {
    case Compositing::Tree: return 1;
    case Compositing::Scanlines: return int(ctx.layout.render[std::size_t(cluster)].ranks.size());
    case Compositing::BinarySwap: break;
  }
  return binary_swap_pieces(ctx.trees[std::size_t(cluster)]);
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

bool collector_returns_tokens(const PipelineContext& ctx) { return ctx.options.compositing == Compositing::Tree; }

}  // namespace pvr
