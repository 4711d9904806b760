#pragma once
// Walks a ray through the supervoxel grid with a 3-D DDA (Amanatides & Woo)
// and reports each maximal run of consecutive full supervoxels as a parameter
// interval [t_a, t_b]. This replaces the dissertation's depth-buffer PARC,
// which rasterised supervoxel faces with graphics hardware and so kept only the
// first and last hit per pixel: the DDA needs no Z-buffer, costs one step per
// supervoxel crossed, and skips the empty gaps *between* full runs too (what
// color-buffer PARC approximated).
//
// The walk has two levels: blocks of kMacro^3 supervoxels first, and the
// supervoxels of a block only where the block holds a full one. Sparse data
// (a few blobs in a large grid) then costs a step per empty block, not per
// empty supervoxel. Every crossing's parameter comes from its plane's index
// alone, so both levels agree on the faces they share to the bit; within a
// block the supervoxels' crossings advance by addition, as a one-level walk's.
#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

#include "pvr/regular/supervoxel_grid.hpp"

namespace pvr {

namespace supervoxel_walk {

// The ray along one axis in supervoxel coordinates q(t) = q0 + dq t.
struct Axis {
  double q0, dq, inv_dq;
  int step;  // +1, -1, or 0 (parallel to the axis's planes)

  // Where the ray crosses plane q = b.
  double crossing(int b) const { return (double(b) - q0) * inv_dq; }
  // Where it leaves [lo, hi + 1) on its way (infinity if it never does).
  double exit_of(int lo, int hi_plus_one) const {
    return step > 0 ? crossing(hi_plus_one) : step < 0 ? crossing(lo) : std::numeric_limits<double>::infinity();
  }
};

// Only the box of full supervoxels is walked: a ray that misses it has no
// runs, and one that crosses it skips the empty cells before and after. A run
// that starts or ends on the box's face takes that plane's crossing directly,
// not by the walk's additions, so its end may differ in the last bits; the
// stretches it selects then differ at most by one lying in an empty
// supervoxel, which adds nothing. Returns false when the ray misses the box.
// Not inlined: inlined, it changed which multiply-adds GCC fused in the 16-bit
// caster and not in the float one, and their images, equal bit for bit
// (test_voxel_types), differed in the last bit.
[[gnu::noinline]] inline bool clip_to_full_box(const SupervoxelGrid& grid, const Axis axis[3], double& t_enter,
                                               double& t_exit) {
  const glm::ivec3 box_lo = grid.full_box_lo(), box_hi = grid.full_box_hi(), counts = grid.counts();
  for (int a = 0; a < 3; ++a) {
    if (box_lo[a] > box_hi[a]) return false;  // nothing is full
    if (axis[a].step == 0) {  // parallel to the axis's planes: in the box's slab or not, as the walk finds its cell
      const int cell = std::clamp(int(std::floor(axis[a].q0)), 0, counts[a] - 1);
      if (cell < box_lo[a] || cell > box_hi[a]) return false;
      continue;
    }
    const int in = axis[a].step > 0 ? box_lo[a] : box_hi[a] + 1, out = axis[a].step > 0 ? box_hi[a] + 1 : box_lo[a];
    if (axis[a].step > 0 ? box_lo[a] > 0 : box_hi[a] + 1 < counts[a]) t_enter = std::max(t_enter, axis[a].crossing(in));
    if (axis[a].step > 0 ? box_hi[a] + 1 < counts[a] : box_lo[a] > 0) t_exit = std::min(t_exit, axis[a].crossing(out));
  }
  return t_enter < t_exit;
}

}  // namespace supervoxel_walk

// Ray p(t) = origin + t * direction in voxel-index coordinates, restricted to
// [t_enter, t_exit] (already clipped to the volume's box). visit(t_a, t_b)
// returns false to stop the walk (early ray termination).
template <class Visit>
void for_each_full_interval(const SupervoxelGrid& grid, glm::dvec3 origin, glm::dvec3 direction, double t_enter,
                            double t_exit, Visit&& visit) {
  using supervoxel_walk::Axis;
  constexpr int M = SupervoxelGrid::kMacro;
  const double k = grid.k(), inv_k = 1.0 / k;  // exact for the usual powers of two
  const glm::ivec3 counts = grid.counts(), macro_counts = grid.macro_counts();
  Axis axis[3];
  for (int a = 0; a < 3; ++a) {  // one division an axis: they are the walk's costliest setup
    const double dq = direction[a] * inv_k;
    axis[a] = {origin[a] * inv_k, dq, dq != 0 ? k / direction[a] : 0.0, dq > 0 ? 1 : dq < 0 ? -1 : 0};
  }
  if (!supervoxel_walk::clip_to_full_box(grid, axis, t_enter, t_exit)) return;
  const std::uint8_t* full = grid.full_flags();
  const std::uint8_t* macro_full = grid.macro_full_flags();
  const std::ptrdiff_t stride[3] = {1, counts.x, std::ptrdiff_t(counts.x) * counts.y};
  const std::ptrdiff_t macro_stride[3] = {1, macro_counts.x, std::ptrdiff_t(macro_counts.x) * macro_counts.y};

  double run_start = 0;
  bool in_run = false;
  // The current supervoxel's fullness at parameter t: opens or closes a run.
  const auto at = [&](bool is_full, double t) {
    if (is_full) {
      if (!in_run) run_start = t, in_run = true;
      return true;
    }
    if (!in_run) return true;
    in_run = false;
    return bool(visit(run_start, t));
  };

  // The cell holding the ray at t_probe (just inside where it enters), per level.
  const auto cell_at = [&](double t_probe, int a, int size, int lo, int hi) {
    return std::clamp(int(std::floor((axis[a].q0 + axis[a].dq * t_probe) / size)), lo, hi);
  };
  const double t_probe = t_enter + 1e-9 * std::max(1.0, std::abs(t_exit - t_enter));

  // The supervoxels of block `mb` from t0 to t1; false once visit stops the walk.
  // `entered`: the axis the ray entered the block through (-1: it starts inside).
  // Within a block the crossings advance by addition, the axes in registers.
  const auto walk_block = [&](const int mb[3], double t0, double t1, int entered) {
    int cell[3], left[3];  // left: crossings before the ray leaves the block
    double next[3];
    std::ptrdiff_t index = 0;
    for (int a = 0; a < 3; ++a) {
      const int lo = mb[a] * M, hi = std::min(lo + M, counts[a]) - 1;
      if (a == entered) cell[a] = axis[a].step > 0 ? lo : hi;
      else cell[a] = cell_at(entered < 0 ? t_probe : t0, a, 1, lo, hi);
      next[a] = axis[a].exit_of(cell[a], cell[a] + 1);
      left[a] = axis[a].step > 0 ? hi - cell[a] : axis[a].step < 0 ? cell[a] - lo : INT_MAX;
      index += cell[a] * stride[a];
    }
    double nx = next[0], ny = next[1], nz = next[2];
    int left_x = left[0], left_y = left[1], left_z = left[2];
    const double delta_x = std::abs(axis[0].inv_dq), delta_y = std::abs(axis[1].inv_dq),
                 delta_z = std::abs(axis[2].inv_dq);
    const std::ptrdiff_t step_x = axis[0].step, step_y = axis[1].step * stride[1], step_z = axis[2].step * stride[2];
    double t = t0;
    while (t < t1) {
      if (!at(full[index] != 0, t)) return false;
      if (nx < ny && nx < nz) {  // the first plane: x's (ties go to the later axis)
        t = std::min(nx, t1);
        if (--left_x < 0) break;  // into the next block
        index += step_x;
        nx += delta_x;
      } else if (ny < nz) {
        t = std::min(ny, t1);
        if (--left_y < 0) break;
        index += step_y;
        ny += delta_y;
      } else {
        t = std::min(nz, t1);
        if (--left_z < 0) break;
        index += step_z;
        nz += delta_z;
      }
    }
    return true;
  };

  // The blocks. The next crossings are three variables, not an array: indexed
  // by the axis just crossed, every step's three loads of them waited on a
  // store to an address known late.
  int mb[3];
  std::ptrdiff_t macro_index = 0;
  for (int a = 0; a < 3; ++a) {
    mb[a] = cell_at(t_probe, a, M, 0, macro_counts[a] - 1);
    macro_index += mb[a] * macro_stride[a];
  }
  const auto block_exit = [&](int a) { return axis[a].exit_of(mb[a] * M, mb[a] * M + M); };
  double next_x = block_exit(0), next_y = block_exit(1), next_z = block_exit(2);
  double t = t_enter;
  int entered = -1;
  while (t < t_exit) {
    // The first plane, ties to the later axis (as in walk_block).
    int a;
    double t_next;
    if (next_x < next_y && next_x < next_z) a = 0, t_next = next_x;
    else if (next_y < next_z) a = 1, t_next = next_y;
    else a = 2, t_next = next_z;
    const double t_out = std::min(t_next, t_exit);
    if (macro_full[macro_index]) {
      if (!walk_block(mb, t, t_out, entered)) return;
    } else if (!at(false, t)) {
      return;
    }
    t = t_out;
    mb[a] += axis[a].step;
    if (mb[a] < 0 || mb[a] >= macro_counts[a]) break;
    macro_index += axis[a].step * macro_stride[a];
    const double crossing = block_exit(a);
    if (a == 0) next_x = crossing;
    else if (a == 1) next_y = crossing;
    else next_z = crossing;
    entered = a;
  }
  if (in_run) visit(run_start, std::min(t, t_exit));
}

}  // namespace pvr
