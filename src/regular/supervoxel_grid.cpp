#include "pvr/regular/supervoxel_grid.hpp"

#include <algorithm>
#include <limits>

#include "pvr/core/error.hpp"

namespace pvr {

SupervoxelGrid::SupervoxelGrid(glm::ivec3 dims, int k) : SupervoxelGrid(dims, k, true) {}

SupervoxelGrid::SupervoxelGrid(glm::ivec3 dims, int k, bool with_ranges) : k_(k), dims_(dims) {
  if (k < 1) throw InputError("supervoxel size must be at least 1, found " + std::to_string(k));
  // Cells span [0, n-1]: ceil((n-1)/k) supervoxels per axis.
  counts_ = (dims_ - 1 + k - 1) / k;
  const std::size_t n = std::size_t(counts_.x) * counts_.y * counts_.z;
  if (with_ranges) {
    min_.assign(n, std::numeric_limits<float>::max());
    max_.assign(n, std::numeric_limits<float>::lowest());
  }
  full_.assign(n, 0);
  macro_counts_ = (counts_ + kMacro - 1) / kMacro;
  macro_full_.assign(std::size_t(macro_counts_.x) * macro_counts_.y * macro_counts_.z, 0);
}

SupervoxelGrid::SupervoxelGrid(const Volume& volume, int k) : SupervoxelGrid(volume.dims, k) {
  add_block(volume, glm::ivec3(0));
}

void SupervoxelGrid::add_block(const Volume& block, glm::ivec3 offset) {
  // Supervoxel c spans voxels c*k .. c*k + k, so voxel g lies in supervoxels (g-1)/k .. g/k.
  const glm::ivec3 last = offset + block.dims - 1;
  const glm::ivec3 c_lo = glm::max(offset - 1, glm::ivec3(0)) / k_, c_hi = glm::min(last / k_, counts_ - 1);
#pragma omp parallel for schedule(dynamic, 1) collapse(2)
  for (int cz = c_lo.z; cz <= c_hi.z; ++cz) {
    for (int cy = c_lo.y; cy <= c_hi.y; ++cy) {
      for (int cx = c_lo.x; cx <= c_hi.x; ++cx) {
        const glm::ivec3 c(cx, cy, cz), a = glm::max(first_voxel(c), offset), b = glm::min(last_voxel(c), last);
        float lo = min_[index(c)], hi = max_[index(c)];
        block.visit([&](const auto* voxels) {
          for (int z = a.z; z <= b.z; ++z) {
            for (int y = a.y; y <= b.y; ++y) {
              const auto* row = voxels + block.index(0, y - offset.y, z - offset.z);
              for (int x = a.x - offset.x; x <= b.x - offset.x; ++x) {
                lo = std::min(lo, float(row[x]));
                hi = std::max(hi, float(row[x]));
              }
            }
          }
        });
        min_[index(c)] = lo;
        max_[index(c)] = hi;
      }
    }
  }
}

void SupervoxelGrid::classify(const std::function<bool(float, float)>& opacity_nonzero) {
  for (std::size_t i = 0; i < full_.size(); ++i) {
    full_[i] = opacity_nonzero(min_[i], max_[i]) ? 1 : 0;
  }
  summarize();
}

void SupervoxelGrid::summarize() {
  full_count_ = std::size_t(std::count(full_.begin(), full_.end(), std::uint8_t(1)));
  std::fill(macro_full_.begin(), macro_full_.end(), 0);
  full_lo_ = counts_;  // stays above full_hi_ when nothing is full
  full_hi_ = glm::ivec3(-1);
  for (int z = 0; z < counts_.z; ++z)
    for (int y = 0; y < counts_.y; ++y)
      for (int x = 0; x < counts_.x; ++x)
        if (full_[index({x, y, z})]) {
          macro_full_[(std::size_t(z / kMacro) * macro_counts_.y + y / kMacro) * macro_counts_.x + x / kMacro] = 1;
          full_lo_ = glm::min(full_lo_, glm::ivec3(x, y, z));
          full_hi_ = glm::max(full_hi_, glm::ivec3(x, y, z));
        }
}

SupervoxelGrid SupervoxelGrid::dilated(int r) const {
  if (r < 0) throw InputError("a supervoxel grid grows by r >= 0 supervoxels, not " + std::to_string(r));
  SupervoxelGrid g(dims_ + 2 * r * k_, k_, false);  // counts_ + 2r supervoxels an axis, flags only
  for (int z = 0; z < counts_.z; ++z)
    for (int y = 0; y < counts_.y; ++y)
      for (int x = 0; x < counts_.x; ++x) g.full_[g.index({x + r, y + r, z + r})] = full_[index({x, y, z})];
  // The cube of side 2r + 1 as three passes of a window along one axis each.
  std::vector<std::uint8_t> grown(g.full_.size());
  const glm::ivec3 n = g.counts_;
  for (int axis = 0; axis < 3; ++axis) {
    for (int z = 0; z < n.z; ++z)
      for (int y = 0; y < n.y; ++y)
        for (int x = 0; x < n.x; ++x) {
          glm::ivec3 c(x, y, z);
          const int at = c[axis];
          std::uint8_t any = 0;
          for (int d = std::max(0, at - r); d <= std::min(n[axis] - 1, at + r); ++d) {
            c[axis] = d;
            any |= g.full_[g.index(c)];
          }
          grown[g.index({x, y, z})] = any;
        }
    g.full_.swap(grown);
  }
  g.summarize();
  return g;
}

std::size_t SupervoxelGrid::full_count_in(glm::ivec3 lo, glm::ivec3 hi) const {
  lo = glm::clamp(lo, glm::ivec3(0), counts_);
  hi = glm::clamp(hi, glm::ivec3(0), counts_);
  std::size_t count = 0;
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x) count += full_[index({x, y, z})];
  return count;
}

}  // namespace pvr
