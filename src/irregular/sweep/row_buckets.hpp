#pragma once
// SliceUpdate::Buckets (internal to irregular/): each scanline's slice without
// events, as a scanline polygon filler keeps its edge table. Once a frame,
// every tetrahedron's scanlines are found from its vertices' projected y —
// from the first at or below its top vertex to the last above its bottom one,
// the sweep's own rule (a vertex at or above the scanline has been passed) —
// and a counting sort files it under its first. A band adds each row's bucket
// to its active set and drops what is past its last row. The mesh is not
// walked, no queue is kept, and a tetrahedron lying between two scanlines is
// never made active (what lock-step races the events for).
#include <cstdint>
#include <vector>

#include "pvr/irregular/sweep/mesh_render_settings.hpp"
#include "slice_sweep.hpp"
#include "sweep_types.hpp"

namespace pvr::sweep_detail {

// The frame's buckets over rows [row_lo, row_hi), shared by the bands.
class TetRowBuckets {
 public:
  TetRowBuckets(const TetMesh& mesh, const std::vector<ScreenVertex>& screen, int row_lo, int row_hi, int threads);

  int row_lo() const { return row_lo_; }
  int row_hi() const { return row_hi_; }
  // Row r's bucket is entries [first(r), first(r + 1)): the tetrahedra whose first row r is.
  std::uint32_t first(int row) const { return start_[std::size_t(row - row_lo_)]; }
  std::uint32_t tet(std::uint32_t entry) const { return tets_[entry]; }
  int last_row(std::uint32_t entry) const { return last_rows_[entry]; }
  std::size_t bytes() const;

 private:
  int row_lo_, row_hi_;
  std::vector<std::uint32_t> start_;     // row_hi - row_lo + 1 offsets
  std::vector<std::uint32_t> tets_;      // by first row, then index
  std::vector<std::int32_t> last_rows_;  // each entry's last row
};

// A band's walk down the buckets.
class BucketSlices {
 public:
  BucketSlices(const SliceSource& c, const TetRowBuckets& buckets)
      : c_(c), buckets_(buckets), next_row_(buckets.row_lo()) {}

  // The slice at `row`: the active tetrahedra of every bucket up to it that
  // reach it. Rows come in increasing order (a band's first may be any).
  void advance_to(int row, MeshFrameStats& stats);

  std::vector<ActiveTet>& active() { return active_; }
  std::int64_t active_edges() const { return active_edges_; }  // with scanline_stats
  std::size_t bytes() const {
    return active_.capacity() * sizeof(ActiveTet) + last_rows_.capacity() * sizeof(std::int32_t);
  }

 private:
  SliceSource c_;
  const TetRowBuckets& buckets_;
  int next_row_;  // the first bucket not yet taken
  std::vector<ActiveTet> active_;
  std::vector<std::int32_t> last_rows_;  // aligned with active_
  std::int64_t active_edges_ = 0;
};

}  // namespace pvr::sweep_detail
