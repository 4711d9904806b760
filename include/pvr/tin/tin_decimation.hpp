#pragma once
// Decimation of a finished TIN (issue 16): fewer triangles at the same
// guarantee. A top-down simplifier (greedy insertion, or Greedy-Cuts) keeps
// vertices that were needed when they were placed but are not any more once
// later ones are in. Each vertex is tried for removal: the hole it leaves (its
// star's link polygon) is re-triangulated by the triangulation whose worst
// triangle is best (polygon_triangulation), and the vertex goes when every
// grid point under the new triangles holds epsilon (and, for strong
// feasibility, every grid-edge crossing of their edges). The cheapest removal
// goes first. Between rounds, data-dependent edge flips lower the error of the
// quadrilaterals they touch, which frees more vertices for the next round.
//
// Kept by construction: coverage (a hole is re-filled inside its own polygon),
// NODATA (the polygon lies inside the old triangles), the domain's boundary (a
// vertex on it goes only from a straight run), point features and the
// vertices and edges of edge features (never removed or flipped), and the
// pinch vertices where two parts of the domain touch.
#include <limits>
#include <memory>

#include "pvr/tin/greedy_cuts.hpp"

namespace pvr {

struct TinDecimationOptions : TinOptions {
  bool flips = true;   // data-dependent edge flips between rounds
  int max_rounds = 6;  // rounds of (removals, flips); each stops when nothing more goes
  // Anytime: the TIN is valid after every removal, so the pass may stop at a
  // deadline and hand over what it has (infinite: run to the end).
  double seconds_budget = std::numeric_limits<double>::infinity();
};

struct TinDecimationStats {
  std::size_t triangles_before = 0, triangles = 0, vertices_before = 0, vertices = 0;
  std::size_t removed = 0, flips = 0, rounds = 0, polygons_too_large = 0;
  bool stopped_by_budget = false;
  std::size_t peak_bytes = 0;  // the mesh, its topology and the queue
  double seconds = 0;
};

// Collects a TIN as it is emitted (a TriangleSink), decimates it, and emits the result.
class TinDecimator {
 public:
  TinDecimator(const HeightField& dem, TinDecimationOptions options);
  ~TinDecimator();
  TinDecimator(const TinDecimator&) = delete;
  TinDecimator& operator=(const TinDecimator&) = delete;

  TriangleSink sink();
  void set_seconds_budget(double seconds);  // from run()'s start
  TinDecimationStats run(const TriangleSink& emit);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Convenience (tests): decimate a TIN in memory.
Tin decimate_tin(const HeightField& dem, const Tin& tin, const TinDecimationOptions& options,
                 TinDecimationStats* stats = nullptr);

}  // namespace pvr
