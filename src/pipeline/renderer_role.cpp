#include <algorithm>
#include <chrono>
#include <limits>

#include "pvr/core/stopwatch.hpp"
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
  ByteReader r(bytes);
  const auto slot = r.get<std::uint32_t>();
  if (payloads_.count(slot) || leaf_renderers_.count(slot))
    throw Error("a leaf for slot " + std::to_string(slot) + " twice");
  leaf_bytes_received_ += bytes.size();
  payloads_[slot].assign(bytes.begin() + std::ptrdiff_t(bytes.size() - r.remaining()), bytes.end());
}

void RendererRole::on_render(std::uint32_t frame, std::uint32_t slot) {
  if (ctx_.group_of(frame) != ctx_.layout.render[std::size_t(cluster_)].group) return;
  pending_.push_back(frame);
  frame_slots_[frame] = slot;
}

const LeafRenderer* RendererRole::leaf_for(std::uint32_t frame) {
  const std::uint32_t slot = frame_slots_.at(frame);
  if (auto it = leaf_renderers_.find(slot); it != leaf_renderers_.end()) return it->second.get();
  auto payload = payloads_.find(slot);
  if (payload == payloads_.end()) return nullptr;  // its step is still on its way
  // A step may send only what changed since an earlier one of the same partition: the latest leaf.
  const LeafRenderer* before = leaf_renderers_.empty() ? nullptr : leaf_renderers_.rbegin()->second.get();
  std::unique_ptr<LeafRenderer> made = ctx_.scene->make_leaf(payload->second, *ctx_.tf, before);
  payloads_.erase(payload);
  latest_ = made.get();
  ++leaves_built_;
  const LeafRenderer* leaf = (leaf_renderers_[slot] = std::move(made)).get();
  leaves_held_peak_ = std::max(leaves_held_peak_, leaf_renderers_.size());
  return leaf;
}

void RendererRole::drop_finished_leaves() {
  // Frames go in slot order: the oldest frame still here needs its slot's leaf, later ones later slots.
  std::uint32_t oldest = std::numeric_limits<std::uint32_t>::max();
  for (std::uint32_t f : rendered_) oldest = std::min(oldest, frame_slots_.at(f));
  for (std::uint32_t f : pending_) oldest = std::min(oldest, frame_slots_.at(f));
  if (oldest == std::numeric_limits<std::uint32_t>::max()) {
    // Nothing waits: keep the latest leaf (a session renders it again; a series' next step builds on it).
    if (leaf_renderers_.size() <= 1) return;
    oldest = leaf_renderers_.rbegin()->first;
  }
  while (leaf_renderers_.size() > 1 && leaf_renderers_.begin()->first < oldest) {
    if (latest_ == leaf_renderers_.begin()->second.get()) latest_ = nullptr;
    leaf_renderers_.erase(leaf_renderers_.begin());
  }
  if (!latest_ && !leaf_renderers_.empty()) latest_ = leaf_renderers_.rbegin()->second.get();
}

bool RendererRole::step(CompositingStrategy& compositing) {
  if (ctx_.scene->exchanges_fragments()) return step_exchange(compositing);
  PVR_CHECK(!compositing_traits(ctx_.options.compositing).needs_fragments,
            "--compositing " + to_string(ctx_.options.compositing) + " with a leaf that has no fragments");
  // Render ahead only as far as the strategy takes images: further frames would only wait in memory.
  if (pending_.empty() || !compositing.accepts_leaf_image() || !leaf_for(pending_.front())) return false;
  const std::uint32_t frame = pending_.front();
  pending_.pop_front();
  compositing.on_leaf_image(frame, render(frame));
  frame_slots_.erase(frame);
  drop_finished_leaves();
  return true;
}

SubImage RendererRole::render(std::uint32_t frame) {
  const Camera& camera = ctx_.cameras.at(frame);
  const LeafRenderer& leaf = *leaf_for(frame);
  const PixelRect rect = leaf.footprint(camera).intersect(ctx_.band_rect(cluster_));
  LeafFrameStats stats;
  SubImage part{rect.empty() ? PixelRect{} : rect, {}};
  part.pixels = leaf.render(camera, part.rect, stats);
  image_bytes_peak_ =
      std::max<std::uint64_t>(image_bytes_peak_, std::uint64_t(part.rect.width()) * part.rect.height() * sizeof(Pixel));
  frames_.push_back({{"frame", frame},
                     {"render_wall_seconds", stats.wall_seconds},
                     {"render_cpu_seconds", stats.cpu_seconds},
                     {"samples", stats.samples},
                     {"footprint_pixels", part.rect.width() * part.rect.height()}});
  return part;
}

std::vector<std::uint8_t> encode_fragment(std::uint32_t frame, int cluster, int from, int piece,
                                          const std::vector<std::uint8_t>& part) {
  ByteWriter w;
  w.put(frame).put<std::int32_t>(cluster).put<std::int32_t>(from).put<std::int32_t>(piece);
  w.put_bytes(part.data(), part.size());
  return std::move(w.bytes());
}

namespace {

// Frames a rank may have begun and not yet handed on: enough to render the
// next frame while the last one's fragments travel, few enough to bound what
// waits in memory.
constexpr std::size_t kFragmentFramesAhead = 2;
// A band's fragments go in this many pieces of rows (section 5.3's scanline
// bands): each piece travels, and is merged, while the next is rendered. Each
// piece restarts the sweep (one pass over the tetrahedra at its first row).
constexpr int kFragmentPieces = 4;

}  // namespace

int RendererRole::pieces() const { return std::max(1, std::min(kFragmentPieces, ctx_.band_rect(cluster_).height())); }

PixelRect RendererRole::piece_rows(int piece) const {
  const PixelRect band = ctx_.band_rect(cluster_);
  return {band.x0, band.y0 + band_row_begin(piece, pieces(), band.height()), band.x1,
          band.y0 + band_row_begin(piece + 1, pieces(), band.height())};
}

FragmentRouting RendererRole::routing() const { return compositing_traits(ctx_.options.compositing).routing; }

void RendererRole::on_fragment(const std::vector<std::uint8_t>& bytes) {
  ByteReader r(bytes);
  const auto frame = r.get<std::uint32_t>();
  const int cluster = r.get<std::int32_t>(), from = r.get<std::int32_t>(), piece = r.get<std::int32_t>();
  const int leaves = int(ctx_.layout.render[std::size_t(cluster_)].ranks.size());
  if (cluster != cluster_ || from < 0 || from >= leaves) throw Error("fragments from an unknown leaf");
  if (piece < 0 || piece >= pieces()) throw Error("fragments of an unknown piece of the band");
  Exchange& e = exchanges_[frame];
  if (e.pieces.empty()) {
    e.pieces.resize(std::size_t(pieces()));
    for (Piece& p : e.pieces) p.parts.resize(std::size_t(leaves)), p.arrived.assign(std::size_t(leaves), 0);
  }
  Piece& p = e.pieces[std::size_t(piece)];
  if (p.arrived[std::size_t(from)]) {
    throw Error("fragments of frame " + std::to_string(frame) + " twice from leaf " + std::to_string(from));
  }
  p.arrived[std::size_t(from)] = 1;
  ++p.count;
  p.parts[std::size_t(from)].assign(bytes.begin() + std::ptrdiff_t(bytes.size() - r.remaining()), bytes.end());
}

bool RendererRole::step_exchange(CompositingStrategy& compositing) {
  // Merging first frees memory and lets the frame go on.
  if (merge_a_complete_piece()) return true;
  if (!rendered_.empty() && (rendered_.size() > 1 || next_piece_ == pieces()) && compositing.accepts_leaf_image()) {
    const std::uint32_t frame = rendered_.front();
    auto it = exchanges_.find(frame);
    if (it != exchanges_.end() && it->second.merged == pieces()) {
      SubImage part = std::move(it->second.image);
      exchanges_.erase(it);
      rendered_.pop_front();
      image_bytes_peak_ = std::max<std::uint64_t>(
          image_bytes_peak_, std::uint64_t(part.rect.width()) * part.rect.height() * sizeof(Pixel));
      frames_[frame_records_.at(frame)]["footprint_pixels"] = part.rect.width() * part.rect.height();
      frame_records_.erase(frame);
      compositing.on_leaf_image(frame, std::move(part));
      frame_slots_.erase(frame);
      drop_finished_leaves();
      return true;
    }
  }
  if (!rendered_.empty() && next_piece_ < pieces()) {
    render_piece(rendered_.back(), next_piece_++);
    return true;
  }
  if (pending_.empty() || rendered_.size() >= kFragmentFramesAhead || !leaf_for(pending_.front())) return false;
  rendered_.push_back(pending_.front());
  pending_.pop_front();
  frame_records_[rendered_.back()] = frames_.size();
  frames_.push_back({{"frame", rendered_.back()},
                     {"render_wall_seconds", 0.0},
                     {"render_cpu_seconds", 0.0},
                     {"samples", 0},
                     {"fragments_made", 0},
                     {"pixels_covered", 0},
                     {"fragment_footprint_pixels", 0},
                     {"fragment_bytes_sent", 0},
                     {"merge_seconds", 0.0},
                     {"fragments_merged", 0},
                     {"fragment_bytes_received", 0},
                     {"pieces", pieces()}});
  next_piece_ = 0;
  render_piece(rendered_.back(), next_piece_++);
  return true;
}

void RendererRole::render_piece(std::uint32_t frame, int piece) {
  const Camera& camera = ctx_.cameras.at(frame);
  LeafFrameStats stats;
  std::vector<std::vector<std::uint8_t>> parts =
      leaf_for(frame)->render_fragments(camera, ctx_.band_rect(cluster_), piece_rows(piece), routing(), stats);
  const auto& ranks = ctx_.layout.render[std::size_t(cluster_)].ranks;
  PVR_CHECK(parts.size() == ranks.size(), "a leaf rendered fragments for another number of leaves");
  std::uint64_t sent = 0;
  for (std::size_t l = 0; l < ranks.size(); ++l) {
    std::vector<std::uint8_t> message = encode_fragment(frame, cluster_, leaf_, piece, parts[l]);
    if (int(l) == leaf_) {
      on_fragment(message);
    } else {
      sent += message.size();
      ctx_.outbox.send(ranks[l], ctx_.tag(kTagFragment), std::move(message));
    }
  }
  nlohmann::json& record = frames_[frame_records_.at(frame)];
  record["render_wall_seconds"] = record["render_wall_seconds"].get<double>() + stats.wall_seconds;
  record["render_cpu_seconds"] = record["render_cpu_seconds"].get<double>() + stats.cpu_seconds;
  record["samples"] = record["samples"].get<std::uint64_t>() + stats.samples;
  record["fragments_made"] = record["fragments_made"].get<std::uint64_t>() + stats.fragments;
  record["pixels_covered"] = record["pixels_covered"].get<std::uint64_t>() + stats.pixels_covered;
  record["fragment_footprint_pixels"] =
      record["fragment_footprint_pixels"].get<std::uint64_t>() + stats.footprint_pixels;
  record["fragment_bytes_sent"] = record["fragment_bytes_sent"].get<std::uint64_t>() + sent;
}

bool RendererRole::merge_a_complete_piece() {
  const int leaves = int(ctx_.layout.render[std::size_t(cluster_)].ranks.size());
  for (auto& [frame, e] : exchanges_) {
    for (int piece = 0; piece < int(e.pieces.size()); ++piece) {
      Piece& p = e.pieces[std::size_t(piece)];
      if (p.merged || p.count < leaves) continue;
      const auto t0 = std::chrono::steady_clock::now();
      std::uint64_t received = 0;
      for (const auto& part : p.parts) received += part.size();
      LeafFrameStats stats;
      const PixelRect rows = fragment_rows(ctx_.band_rect(cluster_), piece_rows(piece), routing(), leaf_, leaves);
      const SubImage merged = leaf_for(frame)->merge_fragments(p.parts, rows, stats);
      e.image = composite_over(e.image, merged);  // pieces hold disjoint rows: the union
      p.merged = true;
      p.parts = {};
      ++e.merged;
      nlohmann::json& record = frames_[frame_records_.at(frame)];
      record["merge_seconds"] = record["merge_seconds"].get<double>() + seconds_since(t0);
      record["fragments_merged"] = record["fragments_merged"].get<std::uint64_t>() + stats.fragments;
      record["fragment_bytes_received"] = record["fragment_bytes_received"].get<std::uint64_t>() + received;
      return true;
    }
  }
  return false;
}

void RendererRole::restart() {
  pending_.clear();
  frame_slots_.clear();
  exchanges_.clear();
  rendered_.clear();
  next_piece_ = 0;
  frame_records_.clear();
  frames_ = nlohmann::json::array();
}

nlohmann::json RendererRole::report() const {
  const BspTree& tree = ctx_.trees[std::size_t(cluster_)];
  nlohmann::json report = {{"role", "render"},
                           {"cluster", cluster_},
                           {"leaf", leaf_},
                           {"full_supervoxels", tree.nodes[std::size_t(tree.leaves[std::size_t(leaf_)])].full},
                           {"memory_bytes",
                            {{"data", latest_ ? latest_->data_bytes() : 0},
                             {"acceleration", latest_ ? latest_->acceleration_bytes() : 0},
                             {"images_peak", image_bytes_peak_}}},
                           {"frames", frames_}};
  if (leaves_built_ > 1) {
    report["series"] = {{"leaves_built", leaves_built_},
                        {"leaves_held_peak", leaves_held_peak_},
                        {"leaf_bytes_received", leaf_bytes_received_}};
  }
  const nlohmann::json content = latest_ ? latest_->describe() : nlohmann::json();
  if (!content.is_null()) report["leaf_content"] = content;
  return report;
}

}  // namespace pvr
