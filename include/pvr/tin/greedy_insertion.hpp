#pragma once
// The baseline Greedy-Cuts is measured against (the dissertation's Table 1):
// top-down greedy insertion. Start from the domain's simplified boundary (the
// same one Greedy-Cuts starts from, as constraints: NODATA holes stay holes),
// then repeatedly insert the grid point farthest (vertically) from the TIN,
// restoring the Delaunay property by local swaps (CGAL's constrained Delaunay
// triangulation), until every grid point is within epsilon. Same error metric
// as weak feasibility. It holds the whole triangulation, unlike Greedy-Cuts.
#include "pvr/tin/greedy_cuts.hpp"

namespace pvr {

struct GreedyInsertionStats {
  std::size_t triangles = 0, insertions = 0;
  std::size_t peak_bytes = 0;  // the triangulation's vertices and faces, and the heap, at their peak
};

GreedyInsertionStats greedy_insertion(const HeightField& dem, double epsilon, const TriangleSink& emit);

}  // namespace pvr
