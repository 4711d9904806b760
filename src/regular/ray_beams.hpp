#pragma once
// Beams: the packets' rays of a few neighbouring pixels share one PARC walk.
// Walking every ray through the supervoxels cost as much as integrating its
// samples (neghip at 512x512: 300 ns a ray). A beam walks one ray instead, its
// axis, through the grid dilated by one supervoxel, and each of its rays
// takes the runs found. A ray that stays within k voxels of the axis on every
// axis at each parameter meets a full supervoxel only where the axis is in a
// full supervoxel of the dilated grid (SupervoxelGrid::dilated), so the runs
// hold every stretch of the ray inside a full supervoxel; the others they hold
// lie in empty supervoxels, where the opacity is zero.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace pvr::beams {

// A tile's rays go in the largest squares (its own side, halved down to
// kSmallest) whose rays stay within one supervoxel of the centre ray; a
// square of kSmallest wider than that walks its rays one by one. The dilation
// costs samples, a supervoxel of empty space around each run: the beams walk
// supervoxels of half the caster's size where those are few enough
// (kFineBeamGridBytes), which a beam of a few pixels still fits in.
constexpr int kSmallest = 4;
constexpr double kFineBeamGridBytes = 16.0 * (1 << 20);  // the finer grid's ranges, held while it is classified

// How far the ray o + t d gets from the axis on any axis over [t0, t1]: on
// each axis |(o - axis_o) + t (d - axis_d)| is convex in t, largest at an end.
inline double spread(const glm::dvec3& axis_o, const glm::dvec3& axis_d, const glm::dvec3& o, const glm::dvec3& d,
                     double t0, double t1) {
  const glm::dvec3 a = glm::abs((o - axis_o) + t0 * (d - axis_d)), b = glm::abs((o - axis_o) + t1 * (d - axis_d));
  return std::max({a.x, a.y, a.z, b.x, b.y, b.z});
}

// Whether a spread fits the dilation by one supervoxel of k voxels, with room for the positions' rounding.
inline bool within_one_supervoxel(double spread, int k) { return spread * (1.0 + 1e-9) + 1e-9 <= double(k); }

// The parameters in [t0, t1] where o + t d lies in the box [0, size] (closed);
// false when there are none.
inline bool clip_to_grid(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& size, double& t0, double& t1) {
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < 0.0 || o[a] > size[a]) return false;
      continue;
    }
    const double ta = (0.0 - o[a]) / d[a], tb = (size[a] - o[a]) / d[a];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t0 < t1;
}

}  // namespace pvr::beams
