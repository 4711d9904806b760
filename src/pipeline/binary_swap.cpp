#include "pvr/pipeline/binary_swap.hpp"

#include <chrono>

#include "pvr/core/error.hpp"
#include "pvr/core/stopwatch.hpp"
#include "pvr/core/view_order.hpp"
#include "pvr/pipeline/roles.hpp"

namespace pvr {
namespace {

// A leaf holding a piece of the band, composited over every leaf below the node.
struct Holder {
  int leaf;
  PixelRect piece;
};

// The holders of `node`'s subtree, in the band's row order, and each leaf's steps so far.
std::vector<Holder> holders_of(const BspTree& tree, int node, PixelRect band, std::vector<SwapSchedule>& out) {
  const BspNode& n = tree.nodes[std::size_t(node)];
  if (n.axis < 0) return {{n.leaf, band}};
  const std::vector<Holder> lower = holders_of(tree, n.children[0], band, out);
  const std::vector<Holder> upper = holders_of(tree, n.children[1], band, out);
  std::vector<Holder> result;
  if (lower.size() == upper.size()) {
    // Both sides hold the same pieces (each a canonical halving of the band): swap halves.
    for (std::size_t i = 0; i < lower.size(); ++i) {
      const PixelRect p = lower[i].piece;
      const int mid = p.y0 + p.height() / 2;
      const PixelRect top{p.x0, p.y0, p.x1, mid}, bottom{p.x0, mid, p.x1, p.y1};
      out[std::size_t(lower[i].leaf)].steps.push_back(
          {SwapStep::Kind::Exchange, node, true, upper[i].leaf, top, {{upper[i].leaf, bottom}}});
      out[std::size_t(upper[i].leaf)].steps.push_back(
          {SwapStep::Kind::Exchange, node, false, lower[i].leaf, bottom, {{lower[i].leaf, top}}});
      result.push_back({lower[i].leaf, top});
      result.push_back({upper[i].leaf, bottom});
    }
    return result;
  }
  // Powers of two both: the side with fewer pieces cuts each into the other side's
  // finer pieces, sends them, and drops out.
  const bool lower_fewer = lower.size() < upper.size();
  const std::vector<Holder>& few = lower_fewer ? lower : upper;
  const std::vector<Holder>& many = lower_fewer ? upper : lower;
  const std::size_t per = many.size() / few.size();
  for (std::size_t i = 0; i < few.size(); ++i) {
    SwapStep away{SwapStep::Kind::SendAway, node, lower_fewer, -1, {}, {}};
    for (std::size_t j = i * per; j < (i + 1) * per; ++j) {
      away.sends.push_back({many[j].leaf, many[j].piece});
      out[std::size_t(many[j].leaf)].steps.push_back(
          {SwapStep::Kind::Receive, node, !lower_fewer, few[i].leaf, many[j].piece, {}});
    }
    out[std::size_t(few[i].leaf)].steps.push_back(std::move(away));
  }
  return many;
}

}  // namespace

std::vector<SwapSchedule> binary_swap_schedule(const BspTree& tree, PixelRect band) {
  std::vector<SwapSchedule> out(tree.leaves.size());
  for (const Holder& h : holders_of(tree, 0, band, out)) {
    out[std::size_t(h.leaf)].to_collector = true;
    out[std::size_t(h.leaf)].piece = h.piece;
  }
  return out;
}

namespace {

// holders_of's count alone: equal sides swap (twice the pieces), unequal ones fold (the larger count).
int pieces_below(const BspTree& tree, int node) {
  const BspNode& n = tree.nodes[std::size_t(node)];
  if (n.axis < 0) return 1;
  const int lower = pieces_below(tree, n.children[0]), upper = pieces_below(tree, n.children[1]);
  return lower == upper ? 2 * lower : std::max(lower, upper);
}

}  // namespace

int binary_swap_pieces(const BspTree& tree) { return pieces_below(tree, 0); }

BinarySwap::BinarySwap(PipelineContext& ctx, int cluster, int leaf)
    : ctx_(ctx),
      cluster_(cluster),
      leaf_(leaf),
      schedule_(binary_swap_schedule(ctx.trees[std::size_t(cluster)], ctx.band_rect(cluster))[std::size_t(leaf)]) {}

int BinarySwap::rank_of(int leaf) const { return ctx_.layout.render[std::size_t(cluster_)].ranks[std::size_t(leaf)]; }

void BinarySwap::on_leaf_image(std::uint32_t frame, SubImage part) {
  buffer_bytes_ += part.pixels.pixels().size() * sizeof(Pixel);
  buffer_bytes_peak_ = std::max(buffer_bytes_peak_, buffer_bytes_);
  frames_.push_back({frame, std::move(part), 0, false});
}

void BinarySwap::on_subimage(const std::vector<std::uint8_t>& bytes) {
  SubImageMessage m = decode_subimage(bytes, ctx_);
  if (m.cluster != cluster_) throw Error("binary swap: a piece of another cluster's band");
  bool expected = false;
  for (const SwapStep& s : schedule_.steps) expected |= s.node == m.node && s.kind != SwapStep::Kind::SendAway;
  if (!expected) throw Error("binary swap: a piece for a node this rank does not composite at");
  const auto [it, fresh] = arrived_.emplace(std::make_pair(m.frame, m.node), std::move(m.image));
  if (!fresh) throw Error("binary swap: two pieces of one frame at one node");
  buffer_bytes_ += it->second.pixels.pixels().size() * sizeof(Pixel);
  buffer_bytes_peak_ = std::max(buffer_bytes_peak_, buffer_bytes_);
}

void BinarySwap::on_token(int, int, int) { throw Error("binary swap takes no tokens"); }

bool BinarySwap::step() {
  bool did = false;
  // Frames in order: a rank never waits on frame f while it owes pieces of an earlier one.
  while (!frames_.empty() && advance(frames_.front())) did = true;
  return did;
}

bool BinarySwap::advance(FrameState& f) {
  const auto release = [&](const SubImage& s) { buffer_bytes_ -= s.pixels.pixels().size() * sizeof(Pixel); };
  if (f.step == schedule_.steps.size()) {
    if (schedule_.to_collector) {
      ctx_.outbox.send(ctx_.layout.collector, ctx_.tag(kTagBand),
                       encode_band(f.frame, cluster_, crop(f.image, schedule_.piece)));
    }
    release(f.image);
    frames_.pop_front();
    return true;
  }
  const SwapStep& s = schedule_.steps[f.step];
  if (!f.sent) {
    for (const auto& [leaf, rows] : s.sends) {
      ctx_.outbox.send(rank_of(leaf), ctx_.tag(kTagSubImage),
                       encode_subimage(f.frame, cluster_, s.node, crop(f.image, rows)));
    }
    f.sent = true;
    if (s.kind == SwapStep::Kind::SendAway) {  // the rest of this frame is composited elsewhere
      release(f.image);
      frames_.pop_front();
    }
    return true;
  }
  const auto it = arrived_.find({f.frame, s.node});
  if (it == arrived_.end()) return false;
  const auto start = std::chrono::steady_clock::now();
  const bool lower_front =
      lower_child_in_front(ctx_.trees[std::size_t(cluster_)], s.node, ctx_.cameras.at(f.frame), ctx_.spacing);
  const SubImage mine = crop(f.image, s.keep);
  const SubImage theirs = crop(it->second, s.keep);
  release(f.image);
  release(it->second);
  f.image = s.lower_side == lower_front ? composite_over(mine, theirs) : composite_over(theirs, mine);
  buffer_bytes_ += f.image.pixels.pixels().size() * sizeof(Pixel);
  arrived_.erase(it);
  records_.push_back(
      {{"frame", f.frame}, {"cluster", cluster_}, {"node", s.node}, {"composite_seconds", seconds_since(start)}});
  ++f.step;
  f.sent = false;
  return true;
}

nlohmann::json BinarySwap::report() const {
  if (schedule_.steps.empty()) return nullptr;
  return {{"strategy", to_string(Compositing::BinarySwap)},
          {"memory_bytes", {{"images_peak", buffer_bytes_peak_}}},
          {"frames", records_}};
}

}  // namespace pvr
