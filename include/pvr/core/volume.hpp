#pragma once
// A regular grid of scalar samples. Voxel centres sit at integer index
// coordinates; the sampled domain is [0, n-1] along each axis (trilinear
// interpolation needs two voxels per axis, so every axis has n >= 2).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace pvr {

// How voxels are held: 8- and 16-bit unsigned data as stored (1 or 2 bytes a
// voxel, the same values), everything else as float32.
enum class VoxelType : std::uint8_t { Float32, UInt8, UInt16 };

std::string voxel_type_name(VoxelType type);

struct Volume {
  glm::ivec3 dims{0};
  glm::dvec3 spacing{1.0};  // physical size of one voxel step along each axis
  VoxelType type = VoxelType::Float32;
  // The voxels, x fastest, then y, then z: in the one vector `type` names.
  std::vector<float> values;
  std::vector<std::uint8_t> values_u8;
  std::vector<std::uint16_t> values_u16;
  float min_value = 0.0f;
  float max_value = 0.0f;
  std::string description;  // where it came from, for messages and stats

  std::size_t voxel_count() const { return static_cast<std::size_t>(dims.x) * dims.y * dims.z; }
  std::size_t index(int x, int y, int z) const { return (static_cast<std::size_t>(z) * dims.y + y) * dims.x + x; }
  float at(int x, int y, int z) const { return value(index(x, y, z)); }
  float value(std::size_t i) const {
    return type == VoxelType::UInt8    ? float(values_u8[i])
           : type == VoxelType::UInt16 ? float(values_u16[i])
                                       : values[i];
  }
  // f(const T* voxels) with T the stored type: the one place code branches on it.
  template <class F>
  decltype(auto) visit(F&& f) const {
    switch (type) {
      case VoxelType::UInt8: return f(values_u8.data());
      case VoxelType::UInt16: return f(values_u16.data());
      default: return f(values.data());
    }
  }
  template <class F>
  decltype(auto) visit(F&& f) {
    switch (type) {
      case VoxelType::UInt8: return f(values_u8.data());
      case VoxelType::UInt16: return f(values_u16.data());
      default: return f(values.data());
    }
  }

  // Extent of the sampled domain in physical units: (dims - 1) * spacing.
  glm::dvec3 physical_extent() const { return glm::dvec3(dims - 1) * spacing; }
  // The unit in which step and opacity are expressed: the smallest spacing.
  double voxel_unit() const;

  void update_range();
  std::size_t bytes_per_voxel() const { return type == VoxelType::UInt8 ? 1 : type == VoxelType::UInt16 ? 2 : 4; }
  std::size_t bytes() const { return values.size() * 4 + values_u8.size() + values_u16.size() * 2; }
};

// The stored voxels as T, which must be the volume's type (a logic error otherwise).
template <class T>
const T* typed_voxels(const Volume& v) {
  const auto check = [&](VoxelType want) {
    if (v.type != want)
      throw std::logic_error("volume holds " + voxel_type_name(v.type) + ", read as " + voxel_type_name(want));
  };
  if constexpr (std::is_same_v<T, std::uint8_t>) return check(VoxelType::UInt8), v.values_u8.data();
  else if constexpr (std::is_same_v<T, std::uint16_t>) return check(VoxelType::UInt16), v.values_u16.data();
  else return check(VoxelType::Float32), v.values.data();
}
template <class T>
T* typed_voxels(Volume& v) {
  return const_cast<T*>(typed_voxels<T>(std::as_const(v)));  // the volume is ours to write
}

// Refuses spacings the renderer cannot do arithmetic with: each must be a normal
// positive double whose reciprocal is finite, and the extent (dims - 1) * spacing
// finite. Throws InputError naming `source` and the spacings.
void check_volume_geometry(const Volume& volume, const std::string& source);

// Checks dims (each >= 2, product fits) and sets them, allocating nothing (a
// reader first checks its file can hold them); throws InputError naming `source`.
void set_volume_dims(Volume& volume, glm::ivec3 dims, const std::string& source);
// Allocates the voxels of `type` for the dims set (zeros), unless they are
// there; refuses what passes the memory limit (--max-memory) with an
// InputError naming `source`.
void allocate_voxels(Volume& volume, const std::string& source, VoxelType type = VoxelType::Float32);
// set_volume_dims, then allocate_voxels.
void allocate_volume(Volume& volume, glm::ivec3 dims, const std::string& source, VoxelType type = VoxelType::Float32);

}  // namespace pvr
