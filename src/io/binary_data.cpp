#include "pvr/io/binary_data.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "pvr/core/error.hpp"

namespace pvr {
namespace {

template <class T>
T load(const std::uint8_t* p, bool swap) {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  }
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

template <class T>
void convert(const std::uint8_t* src, std::size_t count, bool swap, float* dst, const std::string& file,
             std::uint64_t offset) {
  for (std::size_t i = 0; i < count; ++i) {
    const T v = load<T>(src + i * sizeof(T), swap);
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) {
        throw input_error_at_offset(file, offset + i * sizeof(T),
                                    std::string("voxel ") + std::to_string(i) + " is " +
                                        (std::isnan(v) ? "NaN" : "infinite") + ", expected a finite value");
      }
      if (std::abs(double(v)) > 3.0e38) {
        throw input_error_at_offset(file, offset + i * sizeof(T), "voxel value does not fit a 32-bit float");
      }
    }
    dst[i] = float(v);
  }
}

}  // namespace

std::size_t scalar_size(ScalarType type) {
  switch (type) {
    case ScalarType::U8:
    case ScalarType::I8: return 1;
    case ScalarType::U16:
    case ScalarType::I16: return 2;
    case ScalarType::U32:
    case ScalarType::I32:
    case ScalarType::F32: return 4;
    case ScalarType::F64: return 8;
  }
  return 1;
}

std::vector<std::uint8_t> read_file_bytes(const std::string& path) {
  // A directory opens as a stream whose size reads as 2^63 - 1: refuse it first.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw input_error(path, "is a directory, expected a file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw input_error(path, "cannot open file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw input_error(path, "cannot determine file size");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) throw input_error(path, "read failed");
  return bytes;
}

std::vector<std::uint8_t> read_detached_data(const std::string& header, const std::string& field,
                                             const std::string& name, const std::string& path) {
  try {
    return read_file_bytes(path);
  } catch (const InputError& e) {
    throw input_error(header, field + " '" + name + "': " + e.what());
  }
}

void check_room(std::uint64_t values, double min_bytes_each, std::uint64_t available, const std::string& file,
                const std::string& what) {
  // Small claims are left to the reader, which finds the exact line or offset where the data ends.
  constexpr double kSmallBytes = 16.0 * 1024 * 1024;
  if (double(values) * 8.0 < kSmallBytes) return;
  const double need = double(values) * min_bytes_each;
  if (need > double(available)) {
    throw input_error(file, "truncated: " + what + ": " + std::to_string(values) + " values need at least " +
                                std::to_string(std::uint64_t(std::ceil(need))) + " bytes, the file has " +
                                std::to_string(available) + " left");
  }
}

std::uint64_t payload_offset(const std::vector<std::uint8_t>& data, std::uint64_t start, long long skip,
                             std::uint64_t payload_bytes, const std::string& file) {
  if (skip != -1) return start + std::uint64_t(skip);
  if (data.size() < payload_bytes) {
    throw input_error(file, "truncated: expected " + std::to_string(payload_bytes) + " bytes of data, found " +
                                std::to_string(data.size()));
  }
  return data.size() - payload_bytes;
}

void decode_voxels(const std::vector<std::uint8_t>& bytes, std::uint64_t offset, ScalarType type, ByteOrder order,
                   Volume& volume, const std::string& file, bool exact_size) {
  const std::uint64_t need = std::uint64_t(volume.voxel_count()) * scalar_size(type);
  const std::uint64_t have = bytes.size() > offset ? bytes.size() - offset : 0;
  const std::string layout = std::to_string(volume.dims.x) + "x" + std::to_string(volume.dims.y) + "x" +
                             std::to_string(volume.dims.z) + " " + scalar_type_name(type);
  if (have < need) {
    throw input_error_at_offset(
        file, offset,
        "truncated: expected " + std::to_string(need) + " bytes of " + layout + " data, found " + std::to_string(have));
  }
  if (exact_size && have > need) {
    throw input_error_at_offset(file, offset,
                                "size mismatch: " + layout + " needs " + std::to_string(need) +
                                    " bytes but the file holds " + std::to_string(have) +
                                    " (the header's dimensions or type do not match the data)");
  }
  const bool swap = (order == ByteOrder::Big) != (std::endian::native == std::endian::big);
  const std::uint8_t* src = bytes.data() + offset;
  const std::size_t n = volume.voxel_count();
  // 8- and 16-bit unsigned voxels are kept as they are stored: the same values in 1 or 2 bytes.
  if (type == ScalarType::U8) {
    allocate_voxels(volume, file, VoxelType::UInt8);
    std::copy(src, src + n, volume.values_u8.data());
    volume.update_range();
    return;
  }
  if (type == ScalarType::U16) {
    allocate_voxels(volume, file, VoxelType::UInt16);
    std::uint16_t* dst = volume.values_u16.data();
    std::memcpy(dst, src, n * 2);
    if (swap)
      for (std::size_t i = 0; i < n; ++i) dst[i] = std::uint16_t((dst[i] >> 8) | (dst[i] << 8));
    volume.update_range();
    return;
  }
  allocate_voxels(volume, file);
  float* dst = volume.values.data();
  switch (type) {
    case ScalarType::U8: convert<std::uint8_t>(src, n, swap, dst, file, offset); break;
    case ScalarType::I8: convert<std::int8_t>(src, n, swap, dst, file, offset); break;
    case ScalarType::U16: convert<std::uint16_t>(src, n, swap, dst, file, offset); break;
    case ScalarType::I16: convert<std::int16_t>(src, n, swap, dst, file, offset); break;
    case ScalarType::U32: convert<std::uint32_t>(src, n, swap, dst, file, offset); break;
    case ScalarType::I32: convert<std::int32_t>(src, n, swap, dst, file, offset); break;
    case ScalarType::F32: convert<float>(src, n, swap, dst, file, offset); break;
    case ScalarType::F64: convert<double>(src, n, swap, dst, file, offset); break;
  }
  volume.update_range();
}

}  // namespace pvr
