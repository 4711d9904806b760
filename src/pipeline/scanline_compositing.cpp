#include "pvr/pipeline/scanline_compositing.hpp"

#include "pvr/pipeline/roles.hpp"

namespace pvr {

void ScanlineCompositing::on_leaf_image(std::uint32_t frame, SubImage part) {
  ctx_.outbox.send(ctx_.layout.collector, ctx_.tag(kTagBand), encode_band(frame, cluster_, part));
}

void ScanlineCompositing::on_subimage(const std::vector<std::uint8_t>&) {
  throw Error("--compositing scanlines: a sub-image came, but its ranks send only to the collector");
}

void ScanlineCompositing::on_token(int, int, int) {
  throw Error("--compositing scanlines: a token came, but the collector returns none");
}

}  // namespace pvr
