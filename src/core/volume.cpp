#include "pvr/core/volume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/memory_limit.hpp"
#include "pvr/core/number_parsing.hpp"

namespace pvr {

double Volume::voxel_unit() const { return std::min({spacing.x, spacing.y, spacing.z}); }

void Volume::update_range() {
  const std::size_t n = values.size() + values_u8.size() + values_u16.size();
  if (n == 0) {
    min_value = max_value = 0.0f;
    return;
  }
  visit([&](const auto* v) {
    auto [lo, hi] = std::minmax_element(v, v + n);
    min_value = float(*lo);
    max_value = float(*hi);
  });
}

std::string voxel_type_name(VoxelType type) {
  return type == VoxelType::UInt8 ? "uint8" : type == VoxelType::UInt16 ? "uint16" : "float32";
}

void check_volume_geometry(const Volume& volume, const std::string& source) {
  const glm::dvec3 s = volume.spacing;
  const std::string spacings = format_real(s.x) + " " + format_real(s.y) + " " + format_real(s.z);
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isnormal(s[axis]) || !(s[axis] > 0.0) || !std::isfinite(1.0 / s[axis])) {
      throw input_error(source, "spacing " + spacings + ": each must be a positive number from " +
                                    format_real(std::numeric_limits<double>::min()) + " to " +
                                    format_real(std::numeric_limits<double>::max()));
    }
  }
  const double extent = glm::length(volume.physical_extent());
  if (!std::isfinite(extent))
    throw input_error(source, "spacing " + spacings + ": the volume's extent overflows a double");
  // The camera frames the extent's length, whose square must not underflow (below about 1e-154).
  if (!std::isnormal(extent * extent)) {
    throw input_error(source, "spacing " + spacings + ": the volume's extent " + format_real(extent) +
                                  " is too small to frame, expected at least " +
                                  format_real(std::sqrt(std::numeric_limits<double>::min())));
  }
}

void set_volume_dims(Volume& volume, glm::ivec3 dims, const std::string& source) {
  for (int axis = 0; axis < 3; ++axis) {
    if (dims[axis] < 2) {
      throw input_error(source, "dimension " + std::to_string(axis) + " is " + std::to_string(dims[axis]) +
                                    ", expected at least 2 voxels along each axis");
    }
  }
  // Refuse sizes whose element count overflows or exceeds what a process can address.
  const double count = double(dims.x) * double(dims.y) * double(dims.z);
  if (count > double(std::numeric_limits<std::ptrdiff_t>::max()) / sizeof(float)) {
    throw input_error(source, "dimensions " + std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" +
                                  std::to_string(dims.z) + " are too large to address");
  }
  volume.dims = dims;
}

void allocate_voxels(Volume& volume, const std::string& source, VoxelType type) {
  const std::size_t n = volume.voxel_count();
  if (volume.type == type && volume.values.size() + volume.values_u8.size() + volume.values_u16.size() == n) return;
  volume.type = type;
  const glm::ivec3 d = volume.dims;
  require_memory(double(n) * double(volume.bytes_per_voxel()), source + ": " + std::to_string(d.x) + "x" +
                                                                   std::to_string(d.y) + "x" + std::to_string(d.z) +
                                                                   " " + voxel_type_name(type) + " voxels");
  volume.values.clear();
  volume.values_u8.clear();
  volume.values_u16.clear();
  volume.values.shrink_to_fit();
  volume.values_u8.shrink_to_fit();
  volume.values_u16.shrink_to_fit();
  switch (type) {
    case VoxelType::UInt8: volume.values_u8.assign(n, 0); break;
    case VoxelType::UInt16: volume.values_u16.assign(n, 0); break;
    default: volume.values.assign(n, 0.0f); break;
  }
}

void allocate_volume(Volume& volume, glm::ivec3 dims, const std::string& source, VoxelType type) {
  set_volume_dims(volume, dims, source);
  allocate_voxels(volume, source, type);
}

}  // namespace pvr
