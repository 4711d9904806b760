#pragma once
// Greedy-Cuts' starting point: the valid domain of a DEM (the grid triangles
// whose three samples are valid) as simple polygons with simplified edges.
// Its boundary is traced from the grid; NODATA holes are opened by cutting the
// domain along a few grid columns (each hole meets one), so that every piece is
// a simple polygon. Each straight run of the boundary (and of every cut) is
// simplified by the 1-D greedy min-link pass, the same way from both sides, so
// that neighbouring pieces share their vertices. Edge features are simplified
// the same way along their own grid points (section 6.3.2).
#include <functional>
#include <utility>
#include <vector>

#include "polygon_set.hpp"
#include "pvr/io/height_field.hpp"
#include "pvr/tin/tin_features.hpp"

namespace pvr::tin_detail {

// Whether the straight segment a-b of the output stays within epsilon of the DEM
// along itself; `sides` says where the domain lies: 1 left of a -> b, 2 right, 3 both.
using SegmentFits = std::function<bool(P, P, int)>;

struct DomainPlan {
  std::vector<std::vector<P>> loops;              // counter-clockwise simple polygons
  std::vector<std::pair<P, P>> constraint_edges;  // simplified edge features
  std::vector<P> constraint_points;               // point features and the ends of constraint edges
  std::vector<int> cut_columns;
};

DomainPlan plan_domain(const HeightField& dem, const TinFeatures& features, const SegmentFits& fits);

}  // namespace pvr::tin_detail
