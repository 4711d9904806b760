#pragma once
// Greedy-Cuts' error metric (internal to tin/): how far, vertically, a
// triangle or a segment of the TIN strays from the DEM. Weak feasibility asks it
// at the grid points under the triangle; strong feasibility also along the
// edges, where they cross the grid's edges (the DEM's own surface: squares split
// by their (x, y)-(x+1, y+1) diagonal; Figure 25's circles).
#include "polygon_set.hpp"
#include "pvr/io/height_field.hpp"

namespace pvr::tin_detail {

class VerticalError {
 public:
  // Heights are compared with this much slack, relative to the largest: the
  // rounding of the plane's evaluation, not a relaxation of epsilon.
  static constexpr double kRoundingTolerance = 1e-9;

  VerticalError(const HeightField& dem, double epsilon, bool strong);

  // epsilon, with the rounding slack: a deviation within it fits.
  double limit() const { return eps_ + tolerance_; }
  bool has_nodata() const { return has_nodata_; }

  // Worst vertical deviation of triangle (a, b, c) (counter-clockwise) from the
  // DEM, stopping early once over the limit unless `full` is asked for (and
  // infinite over a NODATA sample). Rows are scanned as exact integer spans; a
  // sparse pass first rejects most misfits cheaply. Strong: the edges too,
  // unless `at_grid_points_only`.
  double triangle(P a, P b, P c, bool full = false, bool at_grid_points_only = false) const;
  // The same, stopping early once over `limit` (which may be below epsilon).
  double triangle_up_to(P a, P b, P c, double limit, bool at_grid_points_only = false) const;
  // Greedy insertion's question: the grid point under triangle (a, b, c)
  // (counter-clockwise, inside the domain) farthest from its plane, other than
  // its corners, and how far; 0 (and `where` unchanged) when it holds none.
  double worst_point(P a, P b, P c, P& where) const;
  // The segment a-b against the DEM's surface where it crosses the grid's edges.
  double edge(P a, P b) const;
  // A segment of the output by itself (the boundary and the edge features' 1-D
  // pass): its grid points (weak), every grid-edge crossing (strong).
  double segment(P a, P b) const;

 private:
  double z(P p) const { return h_.at(p.x, p.y); }
  const HeightField& h_;
  double eps_, tolerance_ = 0;
  bool strong_, has_nodata_;
};

}  // namespace pvr::tin_detail
