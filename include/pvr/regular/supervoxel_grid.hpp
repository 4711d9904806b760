#pragma once
// PARC presence acceleration (sections 2.4, 3.2): the volume grouped into
// supervoxels of k^3 voxel cells. Supervoxel c covers index coordinates
// [c*k, (c+1)*k] along each axis, and its min/max spans the voxels
// c*k .. c*k+k *inclusive*: every trilinear sample inside the supervoxel
// interpolates only those voxels, so its value lies in [min, max].
// A supervoxel is *full* when [min, max] meets the transfer function's
// nonzero-opacity range; a sample in a supervoxel that is not full has zero
// opacity, which is why skipping it changes nothing.
#include <cstdint>
#include <functional>
#include <vector>

#include "pvr/core/volume.hpp"

namespace pvr {

class SupervoxelGrid {
 public:
  SupervoxelGrid(const Volume& volume, int k);
  // A grid over a volume of `dims` holding no voxels yet (every supervoxel empty
  // until add_block): for data read piece by piece.
  SupervoxelGrid(glm::ivec3 dims, int k);
  // Widens the supervoxels' ranges with a block of voxels whose first is at `offset`.
  void add_block(const Volume& block, glm::ivec3 offset);

  // Marks each supervoxel full when opacity_nonzero(min, max).
  void classify(const std::function<bool(float lo, float hi)>& opacity_nonzero);

  // This grid grown by r supervoxels on every side (its supervoxel c is this
  // one's c - r), a supervoxel full when a full one lies within r of it on
  // every axis. A point within r*k voxels on every axis of a point in a full
  // supervoxel lies in a full supervoxel of it: one ray's walk through it finds
  // every full supervoxel of the rays around it (ray_beams.hpp). It holds the
  // flags only, no ranges to classify again.
  SupervoxelGrid dilated(int r) const;

  int k() const { return k_; }
  glm::ivec3 counts() const { return counts_; }
  glm::ivec3 volume_dims() const { return dims_; }
  std::size_t size() const { return full_.size(); }
  std::size_t index(glm::ivec3 c) const { return (std::size_t(c.z) * counts_.y + c.y) * counts_.x + c.x; }
  bool full(glm::ivec3 c) const { return full_[index(c)] != 0; }
  const std::uint8_t* full_flags() const { return full_.data(); }  // x fastest, as index()
  float min_value(glm::ivec3 c) const { return min_[index(c)]; }
  float max_value(glm::ivec3 c) const { return max_[index(c)]; }

  // Blocks of kMacro^3 supervoxels, full when any of theirs is: the walk
  // crosses an empty block in one step (supervoxel_traversal.hpp).
  static constexpr int kMacro = 8;
  glm::ivec3 macro_counts() const { return macro_counts_; }
  const std::uint8_t* macro_full_flags() const { return macro_full_.data(); }  // x fastest

  std::size_t full_count() const { return full_count_; }
  // The smallest box of supervoxels holding every full one, inclusive (lo > hi
  // when none is full): rays and pixels outside it need no walk.
  glm::ivec3 full_box_lo() const { return full_lo_; }
  glm::ivec3 full_box_hi() const { return full_hi_; }
  // Full supervoxels with index in [lo, hi) (supervoxel coordinates): for load balancing.
  std::size_t full_count_in(glm::ivec3 lo, glm::ivec3 hi) const;

  // The voxel-index range a supervoxel's samples interpolate from (inclusive).
  glm::ivec3 first_voxel(glm::ivec3 c) const { return c * k_; }
  glm::ivec3 last_voxel(glm::ivec3 c) const { return glm::min(c * k_ + k_, dims_ - 1); }

  std::size_t bytes() const { return min_.size() * sizeof(float) * 2 + full_.size() + macro_full_.size(); }

 private:
  SupervoxelGrid(glm::ivec3 dims, int k, bool with_ranges);  // without ranges: flags only (dilated)
  void summarize();  // the count, blocks and box of the full supervoxels, from full_

  int k_;
  glm::ivec3 dims_, counts_;
  std::vector<float> min_, max_;
  std::vector<std::uint8_t> full_;
  glm::ivec3 macro_counts_;
  std::vector<std::uint8_t> macro_full_;
  std::size_t full_count_ = 0;
  glm::ivec3 full_lo_{0}, full_hi_{-1};
};

}  // namespace pvr
