#pragma once
// Greedy-Cuts (section 6.2): bottom-up DEM -> TIN simplification. The valid
// domain's boundary is simplified by a 1-D greedy min-link pass along each
// straight run (NODATA holes are opened by cuts along grid columns); then each
// untriangulated simple polygon loses triangles by ear cutting, greedy biting
// (with a split when the bite's apex also closes a triangle on the nearest
// edge) and edge splitting, until none is left. Triangles are handed to `emit`
// as they are made; only the polygons' boundaries are held.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "pvr/io/height_field.hpp"
#include "pvr/tin/tin.hpp"
#include "pvr/tin/tin_options.hpp"

namespace pvr {

// Greedy-Cuts' own knobs (pvr tin's --bite-reach, --one-pass, --allow-fallbacks).
struct GreedyCutsTuning {
  // Greedy biting looks for an apex from bite_reach * |e| inwards, halving. The
  // dissertation starts at 1; 4 gives 10-15% fewer triangles on our DEMs (docs/performance.md).
  double bite_reach = 4.0;
  // Weak only: also run the strong pass (its TIN is weakly feasible as well)
  // and make whichever has fewer triangles; three passes instead of one.
  bool keep_smaller_strong = true;
  // Strong: make passes until no least-deviation ear is needed (epsilon holds on
  // the whole surface), at the price of more triangles where dead ends were;
  // false: one pass, the dissertation's relaxation (ears counted and reported).
  bool strict_strong = true;
};

struct GreedyCutsOptions : TinOptions, GreedyCutsTuning {
  // Strong: boxes (x0, y0, x1, y1) where new edges must hold no grid point
  // inside them. Filled by greedy_cuts() itself around the dead ends of an
  // earlier pass (see there); empty for a first pass.
  std::vector<std::array<int, 4>> primitive_edge_boxes;
};

struct GreedyCutsStats {
  std::size_t triangles = 0, ears = 0, bites = 0, splits = 0, edge_splits = 0, thin_bites = 0, full_searches = 0;
  // Least-deviation ears taken when nothing feasible was found (section 6.3.3;
  // strong feasibility only): each may exceed epsilon, and the worst is reported.
  std::size_t fallbacks = 0;
  double worst_fallback_deviation = 0;
  std::size_t fallbacks_over_epsilon_at_grid_points = 0;  // of those, ears not even weakly feasible
  bool made_by_strong_pass = false;                       // weak with keep_smaller_strong: the strong pass won
  std::size_t other_pass_triangles = 0;
  std::size_t strong_passes = 0;              // strong: passes made to get rid of the dead ends
  std::vector<std::array<int, 4>> dead_ends;  // boxes of the polygons a fallback ear was taken in
  std::size_t cut_columns = 0;                // columns cut to open NODATA holes
  std::size_t peak_polygon_vertices = 0;      // the working memory, beyond the height array
  std::size_t peak_polygon_bytes = 0;
};

using TriangleSink = std::function<void(glm::ivec2, glm::ivec2, glm::ivec2)>;

// Throws InputError for a negative epsilon or bad features. A DEM whose valid
// samples span no area (1xN, Nx1, scattered points) gives no triangle.
GreedyCutsStats greedy_cuts(const HeightField& dem, const GreedyCutsOptions& options, const TriangleSink& emit);

// Convenience: the whole TIN in memory (tests, small DEMs).
Tin greedy_cuts_tin(const HeightField& dem, const GreedyCutsOptions& options, GreedyCutsStats* stats = nullptr);

}  // namespace pvr
