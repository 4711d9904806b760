#pragma once
// Greedy-Cuts (section 6.2): bottom-up DEM -> TIN simplification. The domain's
// boundary is first simplified by a 1-D greedy min-link pass along each side;
// then each untriangulated simple polygon loses triangles ("bites") by ear
// cutting, greedy biting (with a split when the bite's apex also closes a
// triangle on the nearest edge) and edge splitting, until none is left.
// Triangles are handed to `emit` as they are made; only the polygons' vertex
// lists are held.
#include <functional>
#include <string>

#include "pvr/io/height_field.hpp"
#include "pvr/tin/tin.hpp"

namespace pvr {

enum class Feasibility { Weak, Strong };

struct GreedyCutsOptions {
  double epsilon = 1.0;
  Feasibility feasibility = Feasibility::Weak;
};

struct GreedyCutsStats {
  std::size_t triangles = 0, ears = 0, bites = 0, splits = 0, edge_splits = 0, full_searches = 0;
  std::size_t fallbacks = 0;  // least-deviation ears taken when nothing feasible was found (strong only)
  std::size_t peak_polygon_vertices = 0;  // the working memory, beyond the height array
};

using TriangleSink = std::function<void(glm::ivec2, glm::ivec2, glm::ivec2)>;

// Throws InputError for what it does not handle: NODATA, grids under 2x2, negative epsilon.
GreedyCutsStats greedy_cuts(const HeightField& dem, const GreedyCutsOptions& options, const TriangleSink& emit);

// Convenience: the whole TIN in memory (tests, small DEMs).
Tin greedy_cuts_tin(const HeightField& dem, const GreedyCutsOptions& options, GreedyCutsStats* stats = nullptr);

}  // namespace pvr
