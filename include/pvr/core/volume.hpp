#pragma once
// A regular grid of scalar samples. Voxel centres sit at integer index
// coordinates; the sampled domain is [0, n-1] along each axis (trilinear
// interpolation needs two voxels per axis, so every axis has n >= 2).
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace pvr {

struct Volume {
  glm::ivec3 dims{0};
  glm::dvec3 spacing{1.0};  // physical size of one voxel step along each axis
  std::vector<float> values;  // x fastest, then y, then z
  float min_value = 0.0f;
  float max_value = 0.0f;
  std::string description;  // where it came from, for messages and stats

  std::size_t voxel_count() const {
    return static_cast<std::size_t>(dims.x) * dims.y * dims.z;
  }
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * dims.y + y) * dims.x + x;
  }
  float at(int x, int y, int z) const { return values[index(x, y, z)]; }

  // Extent of the sampled domain in physical units: (dims - 1) * spacing.
  glm::dvec3 physical_extent() const { return glm::dvec3(dims - 1) * spacing; }
  // The unit in which step and opacity are expressed: the smallest spacing.
  double voxel_unit() const;

  void update_range();
  std::size_t bytes() const { return values.size() * sizeof(float); }
};

// Refuses spacings the renderer cannot do arithmetic with: each must be a normal
// positive double whose reciprocal is finite, and the extent (dims - 1) * spacing
// finite. Throws InputError naming `source` and the spacings.
void check_volume_geometry(const Volume& volume, const std::string& source);

// Checks dims (each >= 2, product fits) and sets them, allocating nothing (a
// reader first checks its file can hold them); throws InputError naming `source`.
void set_volume_dims(Volume& volume, glm::ivec3 dims, const std::string& source);
// Allocates the values for the dims set (zeros), unless they are there; refuses
// what passes the memory limit (--max-memory) with an InputError naming `source`.
void allocate_voxels(Volume& volume, const std::string& source);
// set_volume_dims, then allocate_voxels.
void allocate_volume(Volume& volume, glm::ivec3 dims, const std::string& source);

}  // namespace pvr
