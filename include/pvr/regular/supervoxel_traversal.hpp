#pragma once
// Walks a ray through the supervoxel grid with a 3-D DDA (Amanatides & Woo)
// and reports each maximal run of consecutive full supervoxels as a parameter
// interval [t_a, t_b]. This replaces the dissertation's depth-buffer PARC,
// which rasterised supervoxel faces with graphics hardware and so kept only the
// first and last hit per pixel: the DDA needs no Z-buffer, costs one step per
// supervoxel crossed, and skips the empty gaps *between* full runs too (what
// color-buffer PARC approximated).
#include <cmath>
#include <limits>

#include "pvr/regular/supervoxel_grid.hpp"

namespace pvr {

// Ray p(t) = origin + t * direction in voxel-index coordinates, restricted to
// [t_enter, t_exit] (already clipped to the volume's box). visit(t_a, t_b)
// returns false to stop the walk (early ray termination).
template <class Visit>
void for_each_full_interval(const SupervoxelGrid& grid, glm::dvec3 origin, glm::dvec3 direction, double t_enter,
                            double t_exit, Visit&& visit) {
  const double k = grid.k();
  const glm::ivec3 counts = grid.counts();
  const glm::dvec3 q0 = origin / k, dq = direction / k;  // supervoxel coordinates
  // Start in the cell holding the point just inside the entry.
  const double t_probe = t_enter + 1e-9 * std::max(1.0, std::abs(t_exit - t_enter));
  glm::ivec3 cell, step;
  glm::dvec3 t_max, t_delta;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double q = q0[a] + dq[a] * t_probe;
    cell[a] = std::clamp(int(std::floor(q)), 0, counts[a] - 1);
    if (dq[a] > 0) {
      step[a] = 1;
      t_max[a] = (cell[a] + 1 - q0[a]) / dq[a];
      t_delta[a] = 1.0 / dq[a];
    } else if (dq[a] < 0) {
      step[a] = -1;
      t_max[a] = (cell[a] - q0[a]) / dq[a];
      t_delta[a] = -1.0 / dq[a];
    } else {
      step[a] = 0;
      t_max[a] = kInf;
      t_delta[a] = kInf;
    }
  }
  // Walk by linear index: one add per step instead of an index computation.
  const std::uint8_t* full = grid.full_flags();
  std::size_t index = grid.index(cell);
  const std::ptrdiff_t stride[3] = {step.x, std::ptrdiff_t(step.y) * counts.x,
                                    std::ptrdiff_t(step.z) * counts.x * counts.y};
  double t = t_enter, run_start = 0;
  bool in_run = false;
  while (t < t_exit) {
    const int a = (t_max.x < t_max.y) ? (t_max.x < t_max.z ? 0 : 2) : (t_max.y < t_max.z ? 1 : 2);
    if (full[index]) {
      if (!in_run) {
        run_start = t;
        in_run = true;
      }
    } else if (in_run) {
      in_run = false;
      if (!visit(run_start, t)) return;
    }
    t = std::min(t_max[a], t_exit);
    cell[a] += step[a];
    if (cell[a] < 0 || cell[a] >= counts[a]) break;
    index += stride[a];
    t_max[a] += t_delta[a];
  }
  if (in_run) visit(run_start, std::min(t, t_exit));
}

}  // namespace pvr
