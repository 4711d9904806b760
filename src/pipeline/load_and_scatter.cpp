#include <chrono>

#include <algorithm>
#include <limits>

#include "pvr/core/memory_limit.hpp"
#include "pvr/core/stopwatch.hpp"
#include "pvr/pipeline/roles.hpp"

namespace pvr {
namespace {

// A leaf's bytes on the wire: its slot (a series' frame; 0 for one dataset), then the scene's payload.
std::vector<std::uint8_t> slot_payload(std::uint32_t slot, const std::vector<std::uint8_t>& payload) {
  ByteWriter w;
  w.put(slot).put_bytes(payload.data(), payload.size());
  return std::move(w.bytes());
}

std::vector<int> leaf_counts(const PipelineContext& ctx) {
  std::vector<int> leaves;
  for (const RenderCluster& rc : ctx.layout.render) leaves.push_back(int(rc.ranks.size()));
  return leaves;
}

void send_leaves(PipelineContext& ctx, const ScenePartition& partition, std::uint32_t slot) {
  for (std::size_t c = 0; c < partition.trees.size(); ++c) {
    for (int l = 0; l < int(partition.trees[c].leaves.size()); ++l) {
      ctx.outbox.send(ctx.layout.render[c].ranks[std::size_t(l)], ctx.tag(kTagBlock),
                      slot_payload(slot, ctx.scene->leaf_payload(partition, int(c), l)));
      ctx.outbox.poll();
    }
  }
}

}  // namespace

void load_and_scatter(PipelineContext& ctx) {
  const ScenePartition partition = ctx.scene->partition(ctx.job_of_slot(0), *ctx.tf, leaf_counts(ctx), ctx.options);
  const std::vector<std::uint8_t> encoded = encode_trees(partition);
  decode_trees(encoded, ctx);
  // The trees to every rank (a leaf from another caching rank may overtake them: it waits for them).
  for (int r = 1; r < ctx.layout.world; ++r) {
    if (r != ctx.rank) ctx.outbox.send(r, ctx.tag(kTagTrees), encoded);
  }
  send_leaves(ctx, partition, 0);
  // Timing of frames starts with the data delivered.
  ctx.outbox.drain();
  ctx.scene->release_data();
  // The master learns the data is out once it has the trees.
  if (ctx.rank != 0) ctx.outbox.send(0, ctx.tag(kTagTrees), encoded);
}

bool scatter_step(PipelineContext& ctx, std::uint32_t slot) {
  const ScenePartition partition = ctx.partition();
  if (!ctx.scene->load_step(ctx.job_of_slot(slot), *ctx.tf, partition, leaf_counts(ctx), ctx.options)) {
    ByteWriter w;
    w.put(slot);
    ctx.outbox.send(0, ctx.tag(kTagRepartition), std::move(w.bytes()));
    return false;
  }
  send_leaves(ctx, partition, slot);
  ctx.scene->release_data();
  return true;
}

StepReader::StepReader(const PipelineContext& ctx, int rank) : ctx_(ctx) {
  if (!ctx.series) return;
  // Slot 0 is load_and_scatter's.
  for (std::uint32_t s = 1; s < ctx.series->steps.size(); ++s)
    if (ctx.layout.reader_of(s) == rank) mine_.push_back(s);
  read_ahead_ = std::uint32_t(ctx.options.read_ahead);
}

std::uint32_t StepReader::depth() const {
  if (!ctx_.loaded()) return 0;
  std::uint64_t leaf = 0;
  for (const BspTree& t : ctx_.trees)
    for (int l = 0; l < int(t.leaves.size()); ++l) leaf = std::max(leaf, ctx_.scene->leaf_bytes(t, l));
  // A renderer holds depth + 1 built leaves and as many payloads on their way: two leaves' worth a step.
  const std::uint64_t steps = leaf ? memory_limit() / (2 * leaf) : std::numeric_limits<std::uint64_t>::max();
  return std::uint32_t(std::min<std::uint64_t>(read_ahead_, steps > 1 ? steps - 1 : 0));
}

std::optional<std::uint32_t> StepReader::next(std::uint32_t limit) const {
  if (stopped_ || next_ >= mine_.size() || mine_[next_] > limit) return std::nullopt;
  return mine_[next_];
}

void StepReader::done(std::uint32_t slot, bool kept, double seconds) {
  ++next_;
  if (!kept) stopped_ = true;  // the master partitions again from this slot: later ones are not wanted here
  read_.push_back({{"slot", slot}, {"seconds", seconds}, {"kept_partition", kept}});
}

void StepReader::raise_limit(std::uint32_t frame_requested) { requested_ = std::max(requested_, frame_requested); }

nlohmann::json StepReader::report() const {
  return {{"slots_read", read_}, {"read_ahead", read_ahead_}, {"read_ahead_within_memory", depth()}};
}

}  // namespace pvr
