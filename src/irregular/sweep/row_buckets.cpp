#include "row_buckets.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "active_tets.hpp"

namespace pvr::sweep_detail {

TetRowBuckets::TetRowBuckets(const TetMesh& mesh, const std::vector<ScreenVertex>& screen, int row_lo, int row_hi,
                             int threads)
    : row_lo_(row_lo), row_hi_(row_hi) {
  const std::size_t rows = std::size_t(std::max(0, row_hi - row_lo));
  const std::size_t n = mesh.tets.size();
  // Tetrahedron t's rows, first..last (first > last: it lies between two scanlines).
  const auto rows_of = [&](std::size_t t) {
    const auto& v = mesh.tets[t];
    const double top = std::min(std::min(screen[v[0]].y, screen[v[1]].y), std::min(screen[v[2]].y, screen[v[3]].y));
    const double bottom = std::max(std::max(screen[v[0]].y, screen[v[1]].y), std::max(screen[v[2]].y, screen[v[3]].y));
    return std::pair{MeshCamera::first_row_at_or_below(top, row_lo, row_hi),
                     MeshCamera::first_row_at_or_below(bottom, row_lo, row_hi) - 1};
  };
  // A counting sort on the threads: each counts, then files, one contiguous
  // range of tetrahedra, so a bucket holds its tetrahedra in index order.
  std::vector<std::vector<std::uint32_t>> count(std::size_t(threads), std::vector<std::uint32_t>(rows + 1, 0));
  start_.assign(rows + 1, 0);
#pragma omp parallel num_threads(threads)
  {
    const std::size_t id = std::size_t(omp_get_thread_num()), team = std::size_t(omp_get_num_threads());
    const std::size_t t0 = n * id / team, t1 = n * (id + 1) / team;
    std::vector<std::uint32_t>& mine = count[id];
    for (std::size_t t = t0; t < t1; ++t) {
      const auto [first, last] = rows_of(t);
      if (first <= last) ++mine[std::size_t(first - row_lo)];
    }
#pragma omp barrier
#pragma omp single
    {
      std::uint32_t at = 0;
      for (std::size_t r = 0; r < rows; ++r) {
        start_[r] = at;
        for (std::size_t k = 0; k < team; ++k) {
          const std::uint32_t c = count[k][r];
          count[k][r] = at;  // thread k's next entry in row r
          at += c;
        }
      }
      start_[rows] = at;
      tets_.resize(at);
      last_rows_.resize(at);
    }
    for (std::size_t t = t0; t < t1; ++t) {
      const auto [first, last] = rows_of(t);
      if (first > last) continue;
      const std::uint32_t entry = mine[std::size_t(first - row_lo)]++;
      tets_[entry] = std::uint32_t(t);
      last_rows_[entry] = last;
    }
  }
}

std::size_t TetRowBuckets::bytes() const {
  return start_.capacity() * sizeof(std::uint32_t) + tets_.capacity() * sizeof(std::uint32_t) +
         last_rows_.capacity() * sizeof(std::int32_t);
}

void BucketSlices::advance_to(int row, MeshFrameStats& stats) {
  // Drop what ended above this row, each by the last record (a record is
  // about 170 bytes: compacting would move every one after the first dropped).
  for (std::size_t i = 0; i < active_.size();) {
    if (last_rows_[i] >= row) {
      ++i;
      continue;
    }
    active_[i] = active_.back(), last_rows_[i] = last_rows_.back();
    active_.pop_back(), last_rows_.pop_back();
  }
  for (; next_row_ <= row && next_row_ < buckets_.row_hi(); ++next_row_)
    for (std::uint32_t e = buckets_.first(next_row_); e < buckets_.first(next_row_ + 1); ++e) {
      if (buckets_.last_row(e) < row) continue;  // a band below its rows
      ++stats.activations;
      active_.push_back(make_active(c_.mesh, c_.camera, c_.screen, buckets_.tet(e)));
      last_rows_.push_back(buckets_.last_row(e));
    }
  if (c_.settings.scanline_stats) active_edges_ = count_edges_crossing(c_.mesh, active_, MeshCamera::sample_y(row));
}

}  // namespace pvr::sweep_detail
