#include <cstdio>

#include "pvr/core/transfer_table.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/pipeline/roles.hpp"

namespace pvr {
namespace {

double mib(std::uint64_t bytes) { return double(bytes) / (1024.0 * 1024.0); }

std::uint64_t largest_leaf(const BspTree& tree) {
  std::uint64_t most = 0;
  for (int l = 0; l < int(tree.leaves.size()); ++l) most = std::max(most, leaf_bytes(tree, l));
  return most;
}

// The requested partition, or the equal-volume one when the requested one puts
// more on a rank than the memory cap allows; refuses when neither fits.
BspTree feasible_partition(const SupervoxelGrid& grid, int leaves, const PipelineOptions& options) {
  BspTree tree = build_bsp(grid, leaves, options.balance);
  const std::uint64_t cap = options.memory_cap_bytes;
  if (cap == 0 || largest_leaf(tree) <= cap) return tree;
  const std::uint64_t wanted = largest_leaf(tree);
  if (options.balance == Balance::Content) {
    BspTree naive = build_bsp(grid, leaves, Balance::Naive);
    if (largest_leaf(naive) <= cap) {
      std::fprintf(stderr,
                   "pvr: the content-based partition needs %.1f MiB on one rendering rank, over the %.1f MiB cap; "
                   "using the equal-volume partition instead (%.1f MiB, full-supervoxel max/min %.2f)\n",
                   mib(wanted), mib(cap), mib(largest_leaf(naive)), naive.imbalance());
      return naive;
    }
  }
  throw InputError("no partition into " + std::to_string(leaves) + " leaves fits the memory cap of " +
                   std::to_string(mib(cap)) + " MiB per rendering rank (the largest leaf needs " +
                   std::to_string(mib(wanted)) + " MiB): use more rendering ranks or raise --memory-cap");
}

}  // namespace

void load_and_scatter(PipelineContext& ctx) {
  std::shared_ptr<const Volume> owned = ctx.preloaded_name == ctx.job.dataset ? ctx.preloaded : nullptr;
  if (!owned) owned = std::make_shared<const Volume>(read_volume(ctx.job.dataset));
  const Volume& volume = *owned;
  const RenderSettings& s = ctx.job.settings;
  const TransferTable table(*ctx.tf, s.reference ? std::min(s.step, 1.0 / 16) : s.step, s.exponential);
  SupervoxelGrid grid(volume, ctx.options.balance_supervoxel);
  grid.classify([&](float lo, float hi) { return table.opacity_nonzero_in(lo, hi); });
  std::vector<BspTree> trees;
  for (const RenderCluster& rc : ctx.layout.render) trees.push_back(feasible_partition(grid, int(rc.ranks.size()), ctx.options));
  const std::vector<std::uint8_t> encoded = encode_trees(volume.dims, volume.spacing, trees);
  decode_trees(encoded, ctx);
  // Trees first: a renderer gets them before its block (MPI keeps one sender's order).
  for (int r = 1; r < ctx.layout.world; ++r) {
    if (r != ctx.rank) ctx.outbox.send(r, ctx.tag(kTagBlock), encoded);
  }
  for (std::size_t c = 0; c < trees.size(); ++c) {
    for (int l = 0; l < int(trees[c].leaves.size()); ++l) {
      const VolumeBlock block = VolumeBlock::for_region(volume.dims, trees[c].voxel_lo(l), trees[c].voxel_hi(l));
      const Volume data = extract_block(volume, block);
      ByteWriter w;
      w.put(block);
      w.put_bytes(data.values.data(), data.values.size() * sizeof(float));
      ctx.outbox.send(ctx.layout.render[c].ranks[std::size_t(l)], ctx.tag(kTagBlock), std::move(w.bytes()));
      ctx.outbox.poll();
    }
  }
  // Timing of frames starts with the data delivered.
  ctx.outbox.drain();
  // The master learns the data is out once it has the trees.
  if (ctx.rank != 0) ctx.outbox.send(0, ctx.tag(kTagBlock), encoded);
}

}  // namespace pvr
