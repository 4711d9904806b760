#include <chrono>

#include "pvr/pipeline/roles.hpp"

namespace pvr {

std::vector<std::uint8_t> encode_subimage(std::uint32_t frame, int cluster, int node, const SubImage& image) {
  ByteWriter w;
  w.put(frame).put<std::int32_t>(cluster).put<std::int32_t>(node).put(image.rect);
  w.put_bytes(image.pixels.pixels().data(), image.pixels.pixels().size() * sizeof(Pixel));
  return std::move(w.bytes());
}

std::vector<std::uint8_t> encode_band(std::uint32_t frame, int cluster, const SubImage& image) {
  ByteWriter w;
  w.put(frame).put<std::int32_t>(cluster).put(image.rect);
  const std::vector<std::uint8_t> rgb = image.pixels.to_rgb8();
  w.put_bytes(rgb.data(), rgb.size());
  return std::move(w.bytes());
}

RendererRole::RendererRole(PipelineContext& ctx, int cluster, int leaf)
    : ctx_(ctx), cluster_(cluster), leaf_(leaf), tokens_(ctx.options.tokens) {}

void RendererRole::on_block(const std::vector<std::uint8_t>& bytes) {
  leaf_renderer_ = ctx_.scene->make_leaf(bytes, *ctx_.tf);
}

void RendererRole::on_render(std::uint32_t frame) {
  if (ctx_.group_of(frame) == ctx_.layout.render[std::size_t(cluster_)].group) pending_.push_back(frame);
}

bool RendererRole::step() {
  if (!outgoing_.empty() && tokens_ > 0) {
    auto [tag, bytes] = std::move(outgoing_.front());
    outgoing_.pop_front();
    const BspTree& tree = ctx_.trees[std::size_t(cluster_)];
    const int node = tree.leaves[std::size_t(leaf_)];
    const int parent = tree.nodes[std::size_t(node)].parent;
    ctx_.outbox.send(parent < 0 ? ctx_.layout.collector : ctx_.host_of(cluster_, parent), ctx_.tag(tag), std::move(bytes));
    --tokens_;
    return true;
  }
  // Render ahead by one frame at most: further frames would only wait for tokens in memory.
  if (leaf_renderer_ && !pending_.empty() && outgoing_.empty()) {
    const std::uint32_t frame = pending_.front();
    pending_.pop_front();
    render(frame);
    return true;
  }
  return false;
}

void RendererRole::render(std::uint32_t frame) {
  const Camera& camera = ctx_.cameras.at(frame);
  const PixelRect rect = leaf_renderer_->footprint(camera).intersect(ctx_.band_rect(cluster_));
  LeafFrameStats stats;
  SubImage part{rect, leaf_renderer_->render(camera, rect, stats)};
  image_bytes_peak_ = std::max<std::uint64_t>(image_bytes_peak_, std::uint64_t(rect.width()) * rect.height() * sizeof(Pixel));
  const BspTree& tree = ctx_.trees[std::size_t(cluster_)];
  const int node = tree.leaves[std::size_t(leaf_)];
  const bool root = tree.nodes[std::size_t(node)].parent < 0;  // a one-leaf tree: this rank is its root
  std::vector<std::uint8_t> message = root ? encode_band(frame, cluster_, part) : encode_subimage(frame, cluster_, node, part);
  frames_.push_back({{"frame", frame},
                     {"render_wall_seconds", stats.wall_seconds},
                     {"render_cpu_seconds", stats.cpu_seconds},
                     {"samples", stats.samples},
                     {"footprint_pixels", rect.width() * rect.height()},
                     {"bytes_sent", message.size()}});
  outgoing_.emplace_back(root ? kTagBand : kTagSubImage, std::move(message));
}

nlohmann::json RendererRole::report() const {
  const BspTree& tree = ctx_.trees[std::size_t(cluster_)];
  return {{"role", "render"},
          {"cluster", cluster_},
          {"leaf", leaf_},
          {"full_supervoxels", tree.nodes[std::size_t(tree.leaves[std::size_t(leaf_)])].full},
          {"memory_bytes", {{"data", leaf_renderer_ ? leaf_renderer_->data_bytes() : 0},
                            {"acceleration", leaf_renderer_ ? leaf_renderer_->acceleration_bytes() : 0},
                            {"images_peak", image_bytes_peak_}}},
          {"frames", frames_}};
}

}  // namespace pvr
