#include "pvr/irregular/sweep/mesh_render_settings.hpp"

#include <cmath>

#include "pvr/core/error.hpp"
#include "pvr/core/shared_knobs.hpp"

namespace pvr {

const KnobTable<MeshRenderSettings>& mesh_knobs() {
  using S = MeshRenderSettings;
  static const KnobTable<S> table({
      choice_knob<S>({.name = "integration",
                      .help = "Per-segment integration: exact, midpoint or preintegrated",
                      .stats = "integration"},
                     &S::integration, kSegmentIntegrationNames),
      choice_knob<S>(
          {.name = "order",
           .help = "Depth order along a scanline: incremental (reused pixel to pixel), coherent (and scanline "
                   "to scanline) or tree (balanced tree)",
           .stats = "order"},
          &S::order, kDepthOrderNames),
      choice_knob<S>({.name = "slices",
                      .help = "Scanline to scanline: buckets (each tetrahedron filed under its first scanline), sweep "
                              "(events), or lockstep (events vs. rebuilding the slice, whichever is first)",
                      .stats = "slices"},
                     &S::slices, kSliceUpdateNames),
      integer_knob<S>({.name = "threads",
                       .help = "Threads (bands of scanlines); 0: all cores",
                       .stats = "threads",
                       .expected = "a thread count in 0..1024 (0: all cores)"},
                      &S::threads, 0, 1024),
      real_knob<S>({.name = "unit-length",
                    .help = "World length of one opacity unit (0: bounding-box diagonal / 100)",
                    .stats = "unit_length",
                    .expected = "a non-negative world length (0: bounding-box diagonal / 100)"},
                   &S::unit_length, kNonNegative),
      early_termination_knob<S>(&S::ert),
      reference_knob<S>(&S::reference, "meshes: the naive caster (one process only)", kCli | kSession),
      text_knob<S>({.name = "scanline-stats",
                    .help = "CSV per scanline: active tetrahedra and edges, segments, events, seconds",
                    .places = kCli},
                   &S::scanline_path),
  });
  return table;
}

void MeshRenderSettings::validate() const { mesh_knobs().check(*this); }

std::string to_string(SegmentIntegration m) { return kSegmentIntegrationNames.name(m); }
std::string to_string(DepthOrder o) { return kDepthOrderNames.name(o); }
std::string to_string(SliceUpdate u) { return kSliceUpdateNames.name(u); }

}  // namespace pvr
