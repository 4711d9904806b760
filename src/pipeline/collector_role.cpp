#include <cstdio>

#include "pvr/core/frame_path.hpp"
#include "pvr/core/rle.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/pipeline/image_uplink.hpp"
#include "pvr/pipeline/roles.hpp"

namespace pvr {

void CollectorRole::on_band(const std::vector<std::uint8_t>& bytes) {
  ByteReader r(bytes);
  const auto frame = r.get<std::uint32_t>();
  const int cluster = r.get<std::int32_t>();
  const PixelRect rect = r.get<PixelRect>();
  const int w = ctx_.job.width, h = ctx_.job.height;
  if (cluster < 0 || std::size_t(cluster) >= ctx_.layout.render.size()) throw Error("band from an unknown cluster");
  if (!rect.empty() && (rect.x0 < 0 || rect.y0 < 0 || rect.x1 > w || rect.y1 > h))
    throw Error("band outside the image");
  if (r.remaining() != std::size_t(rect.width()) * rect.height() * 3) throw Error("band message has the wrong size");
  Frame& f = frames_[frame];
  if (f.rgb.empty()) f.rgb.assign(std::size_t(w) * h * 3, 0);
  for (int y = rect.y0; !rect.empty() && y < rect.y1; ++y)
    r.get_bytes(&f.rgb[(std::size_t(y) * w + rect.x0) * 3], std::size_t(rect.width()) * 3);
  ++f.bands;
  // Tokens back to the cluster's root, lazily.
  if (collector_returns_tokens(ctx_) && ++owed_[cluster] >= lazy_token_batch(ctx_.options.tokens)) {
    ByteWriter t;
    t.put<std::int32_t>(cluster).put<std::int32_t>(0).put<std::int32_t>(owed_[cluster]);
    ctx_.outbox.send(ctx_.host_of(cluster, 0), ctx_.tag(kTagToken), std::move(t.bytes()));
    owed_[cluster] = 0;
  }
}

int CollectorRole::pieces_expected(int group) {
  if (pieces_per_group_.empty()) {  // once per configuration: bands come only once the trees are known
    pieces_per_group_.assign(std::size_t(ctx_.layout.groups), 0);
    for (std::size_t c = 0; c < ctx_.layout.render.size(); ++c) {
      pieces_per_group_[std::size_t(ctx_.layout.render[c].group)] += band_pieces(ctx_, int(c));
    }
  }
  return pieces_per_group_[std::size_t(group)];
}

bool CollectorRole::step() {
  bool did = false;
  while (true) {
    auto it = frames_.find(next_);
    if (it == frames_.end()) break;
    if (it->second.bands < pieces_expected(ctx_.group_of(next_))) break;
    const std::vector<std::uint8_t> rle = rle_encode_rgb8(it->second.rgb);
    raw_bytes_ += it->second.rgb.size();
    rle_bytes_ += rle.size();
    if (!ctx_.options.image_uplink.empty()) {
      ImageUplink::to(ctx_.options.image_uplink, ctx_.rank)
          .send(ctx_.options.image_request_id, std::uint32_t(ctx_.job.first_frame) + next_, ctx_.job.width,
                ctx_.job.height, it->second.rgb, ctx_.options.image_rle ? &rle : nullptr);
    } else if (!ctx_.options.discard) {
      const std::string path = format_frame_path(ctx_.job.out_pattern, ctx_.job.first_frame + int(next_));
      write_rgb8_image(path, ctx_.job.width, ctx_.job.height, it->second.rgb);
      written_.push_back(path);
    }
    ByteWriter w;
    w.put(next_).put<std::uint64_t>(it->second.rgb.size()).put<std::uint64_t>(rle.size());
    ctx_.outbox.send(0, ctx_.tag(kTagFrameDone), std::move(w.bytes()));
    frames_.erase(it);
    ++next_;
    did = true;
  }
  return did;
}

nlohmann::json CollectorRole::report() const {
  return {{"frames_written", written_.size()},
          {"raw_bytes", raw_bytes_},
          {"rle_bytes", rle_bytes_},
          {"rle_ratio", rle_bytes_ ? double(raw_bytes_) / double(rle_bytes_) : 0.0}};
}

}  // namespace pvr
