#pragma once
// The independent brute-force check of a TIN against its DEM (issue 6): it
// trusts nothing the simplifier computed. Every valid grid point is located in
// the triangles by exact integer orientation tests; coverage is counted with
// the top-left fill rule (a point on a shared edge or vertex belongs to exactly
// one triangle) and with closed triangles (to find gaps); edges are walked
// grid point by grid point to find T-junctions; and, for strong feasibility,
// the TIN is compared with the DEM's own polyhedral surface (each grid square
// split by its (x, y)-(x+1, y+1) diagonal) at every crossing of a triangle
// edge with a grid edge, where the difference of the two piecewise-linear
// surfaces takes its extremes besides the grid points (Figure 25).
//
// The valid domain is the union of the grid triangles whose three samples are
// valid. Exact coverage is also proved, not sampled: with no T-junction, every
// TIN edge must be matched by the reverse edge of a neighbour except along the
// domain's boundary, where the unmatched edges must trace the boundary exactly
// once (domain on their left). Then the number of triangles over any point is
// 1 inside the domain and 0 outside. Valid samples in no valid grid triangle
// (a 1xN grid, a lone sample amid NODATA) cannot be covered and are counted apart.
#include <string>
#include <vector>

#include "pvr/io/height_field.hpp"
#include "pvr/tin/tin.hpp"

namespace pvr {

struct TinCheck {
  std::size_t points = 0;           // valid grid points in the domain
  std::size_t isolated = 0;         // valid points in no valid grid triangle (not coverable)
  std::size_t unmatched_edges = 0;  // edge-balance defects: gaps, overlaps or spill over the domain's boundary
  std::size_t uncovered = 0;        // valid points in no triangle (gaps)
  std::size_t overlapped = 0;       // points owned by more than one triangle (overlaps)
  std::size_t covered_nodata = 0;   // NODATA points inside a triangle (the TIN must leave holes)
  std::size_t t_junctions = 0;      // vertices lying inside another triangle's edge
  std::size_t degenerate = 0;       // zero-area, clockwise or out-of-grid triangles, invalid vertices
  double max_error = 0;             // max |TIN - H| over valid grid points (weak feasibility)
  double rms_error = 0;
  double max_error_continuous = 0;  // also at triangle-edge / grid-edge crossings (strong feasibility)
  double min_angle_degrees = 180;
  std::size_t slivers = 0;                       // triangles whose smallest angle is under the sliver limit
  std::vector<std::size_t> min_angle_histogram;  // triangles per 5-degree bin of smallest angle
  std::string first_problem;                     // a readable description of the first defect found

  bool covers_exactly_once() const {
    return uncovered == 0 && overlapped == 0 && covered_nodata == 0 && t_junctions == 0 && degenerate == 0 &&
           unmatched_edges == 0;
  }
};

TinCheck check_tin(const HeightField& dem, const Tin& tin, double sliver_degrees = 5.0);

}  // namespace pvr
