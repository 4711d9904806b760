#pragma once
// Stencils (section 5.3): what a sub-mesh's rendering rank emits instead of
// pixels. Per pixel, a stencil is a stretch of the ray between two screen
// depths with its premultiplied colour and opacity. The sweep's stretches
// inside tetrahedra are cut at the regions' planes (RegionTree), so every
// stencil lies in one region, and consecutive stretches of one region that
// share an end point (neighbouring cells along the ray) are merged lazily into
// one stencil. The rank owning a region composites the stencils every rank
// sent it: they cannot overlap (cells are disjoint), so sorting them by depth
// per pixel and compositing front to back gives the region's sub-image.
//
// Early ray termination: a rank stops a ray once its own stencils along it
// reach the opacity threshold (whatever lies between them only adds opacity,
// so what is behind is weighted by at most 1 - ert, as in one process), and a
// region's compositing stops a pixel once it reaches it.
#include <cstdint>
#include <vector>

#include "pvr/core/image.hpp"
#include "pvr/irregular/integration/segment_integration.hpp"
#include "pvr/irregular/parallel/mesh_partition.hpp"
#include "pvr/irregular/sweep/mesh_camera.hpp"
#include "pvr/irregular/sweep/sweep_caster.hpp"

namespace pvr {

struct Stencil {
  std::int32_t x;
  float w0, w1;  // screen depths, w0 <= w1
  Pixel colour;  // premultiplied
};

// One region's stencils on a band of rows; each row's in ray order per pixel.
struct StencilBand {
  PixelRect rect;  // the band: rows rect.y0..y1-1, pixels rect.x0..x1-1
  std::vector<std::vector<Stencil>> rows;
  explicit StencilBand(PixelRect r = {}) : rect(r), rows(std::size_t(r.height())) {}
  std::size_t count() const;
  std::size_t pixels() const;  // pixels with at least one stencil
};

// Where stencils go: cut at the regions' planes, to bands[region]; or, with
// no regions (Ma's scheme), whole, to bands[row_owner[row - first_row]].
struct StencilRouting {
  const RegionTree* regions = nullptr;
  const std::vector<int>* row_owner = nullptr;
  int first_row = 0;
};

// Cuts a sub-mesh's stretches into stencils (a StretchSink for
// sweep_mesh_stretches), written into the bands `to` names; one sink per band of rows.
class StencilSink : public StretchSink {
 public:
  StencilSink(const StencilRouting& to, const MeshCamera& camera, const SegmentIntegrator& integrate, double ert,
              std::vector<StencilBand>& bands);
  void begin_ray(int x, int row, double secant) override;
  void stretch(double w0, double q0, double w1, double q1, double length) override;
  bool ray_done() const override { return 1.0 - transmission_ >= ert_; }
  void end_ray() override;

 private:
  void emit();
  StencilRouting to_;
  const MeshCamera& camera_;
  const SegmentIntegrator& integrate_;
  double ert_;
  std::vector<StencilBand>& bands_;
  std::vector<RegionTree::Span> spans_;
  std::size_t span_ = 0;  // the span the last stretch ended in
  int x_ = 0, row_ = 0;
  double secant_ = 1, transmission_ = 1;
  bool open_ = false;  // a stencil is being merged into
  int open_leaf_ = -1;
  double open_w0_ = 0, open_w1_ = 0;
  Rgba open_colour_;
};

// The rectangle of the pixels the bands' stencils cover (empty: none).
PixelRect stencil_bounds(const std::vector<const StencilBand*>& parts);

// A region's sub-image from every rank's stencils for it (each a band over the
// same rows): front to back per pixel, stopping at `ert`. `rect` is set to the
// pixels some stencil covers (empty: none) and the image has its size.
Image composite_stencils(const std::vector<const StencilBand*>& parts, double ert, PixelRect& rect);

}  // namespace pvr
