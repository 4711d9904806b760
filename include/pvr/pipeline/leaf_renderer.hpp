#pragma once
// What a rendering rank holds: one leaf of the partition, rendered into a
// premultiplied RGBA sub-image of the screen rectangle it can cover. The
// pipeline sends that sub-image up the compositing tree; it never knows whether
// the leaf is a sub-volume, a sub-mesh or anything else (see pipeline/scene.hpp).
#include <cstdint>

#include "pvr/core/camera.hpp"
#include "pvr/core/image.hpp"

namespace pvr {

struct LeafFrameStats {
  double wall_seconds = 0, cpu_seconds = 0;
  std::uint64_t samples = 0;  // the leaf's own unit of work (ray samples, segments, ...)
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
};

}  // namespace pvr
