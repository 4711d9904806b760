// Which compositing strategy a rank plays, and what the collector expects of it
// (the one place that knows them all, as IceT's select.c).
#include "pvr/pipeline/compositing_strategy.hpp"

#include "pvr/core/error.hpp"
#include "pvr/pipeline/binary_swap.hpp"
#include "pvr/pipeline/tree_compositing.hpp"

namespace pvr {

std::string to_string(Compositing c) { return kCompositingNames.name(c); }

Compositing parse_compositing(const std::string& text) { return kCompositingNames.parse(text, "--compositing"); }

std::unique_ptr<CompositingStrategy> make_compositing_strategy(PipelineContext& ctx) {
  if (ctx.options.compositing == Compositing::Tree) return std::make_unique<TreeCompositing>(ctx);
  for (std::size_t c = 0; c < ctx.layout.render.size(); ++c) {
    const auto& ranks = ctx.layout.render[c].ranks;
    for (std::size_t l = 0; l < ranks.size(); ++l) {
      if (ranks[l] == ctx.rank) return std::make_unique<BinarySwap>(ctx, int(c), int(l));
    }
  }
  return nullptr;  // only rendering ranks composite
}

int band_pieces(const PipelineContext& ctx, int cluster) {
  if (ctx.options.compositing == Compositing::Tree) return 1;
  return binary_swap_pieces(ctx.trees[std::size_t(cluster)]);
}

bool collector_returns_tokens(const PipelineContext& ctx) { return ctx.options.compositing == Compositing::Tree; }

}  // namespace pvr
