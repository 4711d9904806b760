#include "pvr/pipeline/roles.hpp"

namespace pvr {

void load_and_scatter(PipelineContext& ctx) {
  std::vector<int> leaves;
  for (const RenderCluster& rc : ctx.layout.render) leaves.push_back(int(rc.ranks.size()));
  const ScenePartition partition = ctx.scene->partition(ctx.job, *ctx.tf, leaves, ctx.options);
  const std::vector<std::uint8_t> encoded = encode_trees(partition);
  decode_trees(encoded, ctx);
  // Trees first: a renderer gets them before its leaf (MPI keeps one sender's order).
  for (int r = 1; r < ctx.layout.world; ++r) {
    if (r != ctx.rank) ctx.outbox.send(r, ctx.tag(kTagBlock), encoded);
  }
  for (std::size_t c = 0; c < partition.trees.size(); ++c) {
    for (int l = 0; l < int(partition.trees[c].leaves.size()); ++l) {
      ctx.outbox.send(ctx.layout.render[c].ranks[std::size_t(l)], ctx.tag(kTagBlock),
                      ctx.scene->leaf_payload(partition, int(c), l));
      ctx.outbox.poll();
    }
  }
  // Timing of frames starts with the data delivered.
  ctx.outbox.drain();
  ctx.scene->release_data();
  // The master learns the data is out once it has the trees.
  if (ctx.rank != 0) ctx.outbox.send(0, ctx.tag(kTagBlock), encoded);
}

}  // namespace pvr
