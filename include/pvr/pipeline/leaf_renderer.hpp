#pragma once
// What a rendering rank holds: one leaf of the partition, rendered into a
// premultiplied RGBA sub-image of the screen rectangle it can cover. The
// pipeline sends that sub-image up the compositing tree; it never knows whether
// the leaf is a sub-volume, a sub-mesh or anything else (see pipeline/scene.hpp).
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "pvr/core/camera.hpp"
#include "pvr/core/image.hpp"
#include "pvr/core/sub_image.hpp"

namespace pvr {

// Where a fragment-exchanging leaf's fragments go: to the leaf owning their
// region (they are clipped at the regions' planes, and each region's image
// goes up the compositing tree), or to the leaf owning their scanlines (Ma's
// scheme, --compositing scanlines: not clipped, and the merge is final).
enum class FragmentRouting { ByRegion, ByScanline };

struct LeafFrameStats {
  double wall_seconds = 0, cpu_seconds = 0;
  std::uint64_t samples = 0;           // the leaf's own unit of work (ray samples, segments, ...)
  std::uint64_t fragments = 0;         // fragments made (render_fragments) or merged (merge_fragments)
  std::uint64_t pixels_covered = 0;    // render_fragments: pixels some fragment covers
  std::uint64_t footprint_pixels = 0;  // render_fragments: their bounding rectangle (what a leaf image would send)
};

class LeafRenderer {
 public:
  virtual ~LeafRenderer() = default;
  // The pixels the leaf can cover in this view (a superset is fine, a subset is not).
  virtual PixelRect footprint(const Camera& camera) const = 0;
  // Exactly the pixels of `rect`, as an image of rect's size.
  virtual Image render(const Camera& camera, PixelRect rect, LeafFrameStats& stats) const = 0;
  // Bytes held: the leaf's data, and what the renderer built on top of it.
  virtual std::uint64_t data_bytes() const = 0;
  virtual std::uint64_t acceleration_bytes() const = 0;
  // What the leaf holds, for the rank's report (e.g. its tetrahedra); null for nothing more.
  virtual nlohmann::json describe() const { return nullptr; }

  // Leaves whose data reaches into other leaves' regions (a sub-mesh: its
  // tetrahedra cross the cuts) cannot draw their region alone. They exchange
  // fragments instead: each renders one message per leaf of its cluster (the
  // fragments lying in that leaf's region, perhaps none), the pipeline sends
  // them to the ranks rendering those leaves, and each leaf merges what every
  // leaf sent it into its region's sub-image, which then goes up the
  // compositing tree as any leaf image does.
  virtual bool exchanges_fragments() const { return false; }
  // Fragments on rows `rows` of the cluster's `band` (the pipeline sends a
  // band's fragments in pieces of rows, so they travel while the next are
  // rendered): element l for leaf l (ByScanline: on the part of `rows` that
  // scanline_owner_rows gives leaf l).
  virtual std::vector<std::vector<std::uint8_t>> render_fragments(const Camera&, PixelRect /*band*/, PixelRect /*rows*/,
                                                                  FragmentRouting, LeafFrameStats&) const {
    return {};
  }
  // The sub-image of this leaf's region (ByRegion) or of its scanlines
  // (ByScanline) on `rows` (the piece's, or their part this leaf owns) from
  // every leaf's fragments for it (element l from leaf l, this one's
  // included); throws Error for malformed fragments.
  virtual SubImage merge_fragments(const std::vector<std::vector<std::uint8_t>>&, PixelRect /*rows*/,
                                   LeafFrameStats&) const {
    return {};
  }
};

}  // namespace pvr
