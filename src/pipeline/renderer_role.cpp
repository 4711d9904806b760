#include <chrono>

#include "pvr/pipeline/roles.hpp"

namespace pvr {

std::vector<std::uint8_t> encode_subimage(std::uint32_t frame, int cluster, int node, const SubImage& image) {
  ByteWriter w;
  w.put(frame).put<std::int32_t>(cluster).put<std::int32_t>(node).put(image.rect);
  w.put_bytes(image.pixels.pixels().data(), image.pixels.pixels().size() * sizeof(Pixel));
  return std::move(w.bytes());
}

SubImageMessage decode_subimage(const std::vector<std::uint8_t>& bytes, const PipelineContext& ctx) {
  ByteReader r(bytes);
  SubImageMessage m;
  m.frame = r.get<std::uint32_t>();
  m.cluster = r.get<std::int32_t>();
  m.node = r.get<std::int32_t>();
  const PixelRect rect = r.get<PixelRect>();
  if (m.cluster < 0 || std::size_t(m.cluster) >= ctx.trees.size()) throw Error("sub-image for an unknown cluster");
  if (m.node < 0 || std::size_t(m.node) >= ctx.trees[std::size_t(m.cluster)].nodes.size()) {
    throw Error("sub-image of an unknown tree node");
  }
  const bool empty = rect.empty();
  if (!empty && (rect.x0 < 0 || rect.y0 < 0 || rect.x1 > ctx.job.width || rect.y1 > ctx.job.height)) {
    throw Error("sub-image outside the image");
  }
  m.image.rect = empty ? PixelRect{} : rect;
  const std::size_t pixels = std::size_t(m.image.rect.width()) * std::size_t(m.image.rect.height());
  if (r.remaining() != pixels * sizeof(Pixel)) throw Error("sub-image message has the wrong size");
  m.image.pixels = Image(m.image.rect.width(), m.image.rect.height());
  r.get_bytes(m.image.pixels.pixels().data(), pixels * sizeof(Pixel));
  return m;
}

std::vector<std::uint8_t> encode_band(std::uint32_t frame, int cluster, const SubImage& image) {
  ByteWriter w;
  w.put(frame).put<std::int32_t>(cluster).put(image.rect);
  const std::vector<std::uint8_t> rgb = image.pixels.to_rgb8();
  w.put_bytes(rgb.data(), rgb.size());
  return std::move(w.bytes());
}

RendererRole::RendererRole(PipelineContext& ctx, int cluster, int leaf) : ctx_(ctx), cluster_(cluster), leaf_(leaf) {}

void RendererRole::on_block(const std::vector<std::uint8_t>& bytes) {
  leaf_renderer_ = ctx_.scene->make_leaf(bytes, *ctx_.tf);
}

void RendererRole::on_render(std::uint32_t frame) {
  if (ctx_.group_of(frame) == ctx_.layout.render[std::size_t(cluster_)].group) pending_.push_back(frame);
}

bool RendererRole::step(CompositingStrategy& compositing) {
  // Render ahead only as far as the strategy takes images: further frames would only wait in memory.
  if (!leaf_renderer_ || pending_.empty() || !compositing.accepts_leaf_image()) return false;
  const std::uint32_t frame = pending_.front();
  pending_.pop_front();
  compositing.on_leaf_image(frame, render(frame));
  return true;
}

SubImage RendererRole::render(std::uint32_t frame) {
  const Camera& camera = ctx_.cameras.at(frame);
  const PixelRect rect = leaf_renderer_->footprint(camera).intersect(ctx_.band_rect(cluster_));
  LeafFrameStats stats;
  SubImage part{rect.empty() ? PixelRect{} : rect, {}};
  part.pixels = leaf_renderer_->render(camera, part.rect, stats);
  image_bytes_peak_ = std::max<std::uint64_t>(image_bytes_peak_, std::uint64_t(part.rect.width()) * part.rect.height() * sizeof(Pixel));
  frames_.push_back({{"frame", frame},
                     {"render_wall_seconds", stats.wall_seconds},
                     {"render_cpu_seconds", stats.cpu_seconds},
                     {"samples", stats.samples},
                     {"footprint_pixels", part.rect.width() * part.rect.height()}});
  return part;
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
