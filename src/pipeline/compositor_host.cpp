#include <chrono>

#include "pvr/pipeline/roles.hpp"
#include "pvr/core/view_order.hpp"

namespace pvr {

void CompositorHost::host(int cluster, int node) {
  Node n;
  n.cluster = cluster;
  n.node = node;
  n.tokens_up = ctx_.options.tokens;
  nodes_.emplace(std::make_pair(cluster, node), std::move(n));
}

void CompositorHost::on_subimage(const std::vector<std::uint8_t>& bytes) {
  ByteReader r(bytes);
  const auto frame = r.get<std::uint32_t>();
  const int cluster = r.get<std::int32_t>(), sender = r.get<std::int32_t>();
  SubImage part;
  part.rect = r.get<PixelRect>();
  if (cluster < 0 || std::size_t(cluster) >= ctx_.trees.size()) throw Error("sub-image for an unknown cluster");
  const BspTree& tree = ctx_.trees[std::size_t(cluster)];
  if (sender <= 0 || std::size_t(sender) >= tree.nodes.size()) throw Error("sub-image from an unknown tree node");
  const int parent = tree.nodes[std::size_t(sender)].parent;
  auto it = nodes_.find({cluster, parent});
  if (it == nodes_.end()) throw Error("sub-image for a node this rank does not host");
  const std::size_t pixels = std::size_t(part.rect.width()) * std::size_t(part.rect.height());
  if (r.remaining() != pixels * sizeof(Pixel)) throw Error("sub-image message has the wrong size");
  part.pixels = Image(part.rect.width(), part.rect.height());
  r.get_bytes(part.pixels.pixels().data(), pixels * sizeof(Pixel));
  const int side = tree.nodes[std::size_t(parent)].children[0] == sender ? 0 : 1;
  auto& slot = it->second.frames[frame][std::size_t(side)];
  if (slot) throw Error("two sub-images of one frame from one child");
  buffer_bytes_ += pixels * sizeof(Pixel);
  buffer_bytes_peak_ = std::max(buffer_bytes_peak_, buffer_bytes_);
  slot = std::move(part);
}

void CompositorHost::on_token(int cluster, int node, int count) {
  auto it = nodes_.find({cluster, node});
  if (it == nodes_.end()) throw Error("token for a node this rank does not host");
  it->second.tokens_up += count;
}

bool CompositorHost::step() {
  bool did = false;
  for (auto& [key, node] : nodes_) {
    while (try_composite(node)) did = true;
  }
  return did;
}

bool CompositorHost::try_composite(Node& n) {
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
                    std::size_t(upper.pixels.width()) * upper.pixels.height()) * sizeof(Pixel);
  n.frames.erase(it);
  const int parent = tree.nodes[std::size_t(n.node)].parent;
  std::vector<std::uint8_t> message =
      parent < 0 ? encode_band(frame, n.cluster, result) : encode_subimage(frame, n.cluster, n.node, result);
  const std::size_t sent = message.size();
  ctx_.outbox.send(parent < 0 ? ctx_.layout.collector : ctx_.host_of(n.cluster, parent), ctx_.tag(parent < 0 ? kTagBand : kTagSubImage),
                   std::move(message));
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
                     {"composite_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()},
                     {"bytes_sent", sent}});
  return true;
}

nlohmann::json CompositorHost::report() const {
  nlohmann::json hosted = nlohmann::json::array();
  for (const auto& [key, n] : nodes_) hosted.push_back({{"cluster", n.cluster}, {"node", n.node}});
  return {{"nodes", hosted}, {"memory_bytes", {{"images_peak", buffer_bytes_peak_}}}, {"frames", frames_}};
}

}  // namespace pvr
