#include "pvr/pipeline/tree_compositing.hpp"

#include <chrono>

#include "pvr/core/stopwatch.hpp"
#include "pvr/core/view_order.hpp"
#include "pvr/pipeline/roles.hpp"

namespace pvr {

TreeCompositing::TreeCompositing(PipelineContext& ctx) : ctx_(ctx) {
  for (std::size_t c = 0; c < ctx_.trees.size(); ++c) {
    const BspTree& tree = ctx_.trees[c];
    const auto& ranks = ctx_.layout.render[c].ranks;
    for (std::size_t l = 0; l < ranks.size(); ++l) {
      if (ranks[l] == ctx_.rank) leaf_ = Leaf{int(c), tree.leaves[l], ctx_.options.tokens};
    }
    for (int node : tree.internal_breadth_first()) {
      if (ctx_.host_of(int(c), node) != ctx_.rank) continue;
      Node n;
      n.cluster = int(c);
      n.node = node;
      n.tokens_up = ctx_.options.tokens;
      nodes_.emplace(std::make_pair(int(c), node), std::move(n));
    }
  }
}

void TreeCompositing::on_leaf_image(std::uint32_t frame, SubImage part) {
  PVR_CHECK(leaf_, "a leaf image on a rank that renders no leaf");
  const bool root =
      ctx_.trees[std::size_t(leaf_->cluster)].nodes[std::size_t(leaf_->node)].parent < 0;  // a one-leaf tree
  outgoing_.emplace_back(
      root ? kTagBand : kTagSubImage,
      root ? encode_band(frame, leaf_->cluster, part) : encode_subimage(frame, leaf_->cluster, leaf_->node, part));
}

bool TreeCompositing::send_leaf_image() {
  if (outgoing_.empty() || leaf_->tokens <= 0) return false;
  auto [tag, bytes] = std::move(outgoing_.front());
  outgoing_.pop_front();
  const int parent = ctx_.trees[std::size_t(leaf_->cluster)].nodes[std::size_t(leaf_->node)].parent;
  ctx_.outbox.send(parent < 0 ? ctx_.layout.collector : ctx_.host_of(leaf_->cluster, parent), ctx_.tag(tag),
                   std::move(bytes));
  --leaf_->tokens;
  return true;
}

void TreeCompositing::on_subimage(const std::vector<std::uint8_t>& bytes) {
  SubImageMessage m = decode_subimage(bytes, ctx_);
  const int cluster = m.cluster, sender = m.node;
  const std::uint32_t frame = m.frame;
  SubImage part = std::move(m.image);
  const BspTree& tree = ctx_.trees[std::size_t(cluster)];
  if (sender <= 0) throw Error("sub-image from the root node");
  const int parent = tree.nodes[std::size_t(sender)].parent;
  auto it = nodes_.find({cluster, parent});
  if (it == nodes_.end()) throw Error("sub-image for a node this rank does not host");
  const std::size_t pixels = std::size_t(part.rect.width()) * std::size_t(part.rect.height());
  const int side = tree.nodes[std::size_t(parent)].children[0] == sender ? 0 : 1;
  auto& slot = it->second.frames[frame][std::size_t(side)];
  if (slot) throw Error("two sub-images of one frame from one child");
  buffer_bytes_ += pixels * sizeof(Pixel);
  buffer_bytes_peak_ = std::max(buffer_bytes_peak_, buffer_bytes_);
  slot = std::move(part);
}

void TreeCompositing::on_token(int cluster, int node, int count) {
  if (auto it = nodes_.find({cluster, node}); it != nodes_.end()) {
    it->second.tokens_up += count;
  } else if (leaf_ && leaf_->cluster == cluster && leaf_->node == node) {
    leaf_->tokens += count;
  } else {
    throw Error("token for a node this rank does not host");
  }
}

bool TreeCompositing::step() {
  bool did = false;
  while (leaf_ && send_leaf_image()) did = true;
  for (auto& [key, node] : nodes_) {
    while (try_composite(node)) did = true;
  }
  return did;
}

bool TreeCompositing::try_composite(Node& n) {
  // Children send frames in order, so only the oldest frame can be complete.
  if (n.tokens_up <= 0 || n.frames.empty()) return false;
  auto it = n.frames.begin();
  if (!it->second[0] || !it->second[1]) return false;
  // The master's render action for the frame may still be on its way.
  if (!ctx_.cameras.count(it->first)) return false;
  const auto start = std::chrono::steady_clock::now();
  const std::uint32_t frame = it->first;
  const BspTree& tree = ctx_.trees[std::size_t(n.cluster)];
  const bool lower_front = lower_child_in_front(tree, n.node, ctx_.cameras.at(frame), ctx_.spacing);
  SubImage& lower = *it->second[0];
  SubImage& upper = *it->second[1];
  const SubImage result = lower_front ? composite_over(lower, upper) : composite_over(upper, lower);
  buffer_bytes_ -= (std::size_t(lower.pixels.width()) * lower.pixels.height() +
                    std::size_t(upper.pixels.width()) * upper.pixels.height()) *
                   sizeof(Pixel);
  n.frames.erase(it);
  const int parent = tree.nodes[std::size_t(n.node)].parent;
  std::vector<std::uint8_t> message =
      parent < 0 ? encode_band(frame, n.cluster, result) : encode_subimage(frame, n.cluster, n.node, result);
  const std::size_t sent = message.size();
  ctx_.outbox.send(parent < 0 ? ctx_.layout.collector : ctx_.host_of(n.cluster, parent),
                   ctx_.tag(parent < 0 ? kTagBand : kTagSubImage), std::move(message));
  --n.tokens_up;
  // Tokens go back to the children lazily, in batches.
  const int batch = lazy_token_batch(ctx_.options.tokens);
  for (int side = 0; side < 2; ++side) {
    if (++n.owed[side] < batch) continue;
    const int child = tree.nodes[std::size_t(n.node)].children[side];
    ByteWriter w;
    w.put<std::int32_t>(n.cluster).put<std::int32_t>(child).put<std::int32_t>(n.owed[side]);
    ctx_.outbox.send(ctx_.host_of(n.cluster, child), ctx_.tag(kTagToken), std::move(w.bytes()));
    n.owed[side] = 0;
  }
  frames_.push_back({{"frame", frame},
                     {"cluster", n.cluster},
                     {"node", n.node},
                     {"composite_seconds", seconds_since(start)},
                     {"bytes_sent", sent}});
  return true;
}

nlohmann::json TreeCompositing::report() const {
  if (nodes_.empty()) return nullptr;
  nlohmann::json hosted = nlohmann::json::array();
  for (const auto& [key, n] : nodes_) hosted.push_back({{"cluster", n.cluster}, {"node", n.node}});
  return {{"nodes", hosted}, {"memory_bytes", {{"images_peak", buffer_bytes_peak_}}}, {"frames", frames_}};
}

}  // namespace pvr
