// VolVis SLC: ASCII header "11111", "X Y Z BITS", "SX SY SZ",
// "UNIT ORIGIN MODIFICATION COMPRESSION", an icon ("W H X" then 3*W*H bytes),
// then per slice "<nbytes> X" and that many bytes, run-length encoded when
// COMPRESSION is 1: a control byte with the high bit clear repeats the next
// byte N times, with it set copies N literal bytes (N = low 7 bits); 0 ends.
#include <string>

#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/header_lines.hpp"
#include "pvr/io/text_tokens.hpp"
#include "pvr/io/volume_readers.hpp"

namespace pvr {
Volume read_slc(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  TextTokens in(bytes, path, TextTokens::Places::Offsets, false);
  in.limit_token_length(32);
  if (in.expect("the SLC magic number 11111") != "11111") throw in.error("not an SLC file: expected magic 11111");
  glm::ivec3 dims;
  for (int a = 0; a < 3; ++a) {
    const long long d = in.integer("a dimension");
    if (d <= 0 || d > (1 << 20))
      throw in.error("dimension " + std::to_string(d) + " is out of range, expected 1..1048576");
    dims[a] = int(d);
  }
  const long long bits = in.integer("bits per voxel");
  if (bits != 8) throw in.error("unsupported bits per voxel " + std::to_string(bits) + ", expected 8");
  Volume volume;
  for (int a = 0; a < 3; ++a) {
    volume.spacing[a] = in.real("voxel scale");
    if (!(volume.spacing[a] > 0)) throw in.error("voxel scale must be positive");
  }
  in.integer("unit type");
  in.integer("data origin");
  in.integer("data modification");
  const long long compression = in.integer("compression (0 or 1)");
  if (compression != 0 && compression != 1) {
    throw in.error("unknown compression " + std::to_string(compression) + ", expected 0 (none) or 1 (run-length)");
  }
  const long long icon_w = in.integer("icon width"), icon_h = in.integer("icon height");
  if (icon_w < 0 || icon_h < 0 || icon_w > 4096 || icon_h > 4096) throw in.error("icon size out of range");
  in.expect_literal("X");
  in.skip(std::uint64_t(icon_w * icon_h * 3), "icon");

  // Each slice takes at least its "N X" line and, run-length coded, 2 bytes a 127 voxels.
  set_volume_dims(volume, dims, path);
  check_room(volume.voxel_count(), compression ? 2.0 / 127 : 1.0, bytes.size() - in.offset(), path,
             "the slices' voxels");
  check_room(std::uint64_t(dims.z), 4.0, bytes.size() - in.offset(), path, "the slices' byte counts");
  allocate_voxels(volume, path, VoxelType::UInt8);  // SLC voxels are bytes: kept as bytes
  const std::size_t slice_size = std::size_t(dims.x) * dims.y;
  for (int z = 0; z < dims.z; ++z) {
    const std::string slice = "slice " + std::to_string(z);
    const long long nbytes = in.integer("the byte count of " + slice);
    if (nbytes < 0) throw in.error(slice + ": negative byte count");
    in.expect_literal("X");
    const std::uint64_t start = in.offset();
    in.skip(std::uint64_t(nbytes), slice);
    std::uint8_t* out = volume.values_u8.data() + z * slice_size;
    if (compression == 0) {
      if (std::size_t(nbytes) != slice_size) {
        throw input_error_at_offset(
            path, start, slice + " has " + std::to_string(nbytes) + " bytes, expected " + std::to_string(slice_size));
      }
      for (std::size_t i = 0; i < slice_size; ++i) out[i] = bytes[start + i];
      continue;
    }
    std::size_t produced = 0;
    std::uint64_t p = start;
    const std::uint64_t end = start + std::uint64_t(nbytes);
    const auto overflow = [&](std::uint64_t at) {
      return input_error_at_offset(path, at,
                                   slice + " decodes to more than the " + std::to_string(slice_size) + " voxels of a " +
                                       std::to_string(dims.x) + "x" + std::to_string(dims.y) + " slice");
    };
    while (p < end) {
      const std::uint8_t control = bytes[p++];
      const std::size_t n = control & 0x7f;
      if (n == 0) break;  // end of slice
      if (produced + n > slice_size) throw overflow(p - 1);
      if (control & 0x80) {
        if (end - p < n)
          throw input_error_at_offset(
              path, p, slice + ": run of " + std::to_string(n) + " literal bytes runs past the slice's data");
        for (std::size_t i = 0; i < n; ++i) out[produced++] = bytes[p++];
      } else {
        if (p >= end) throw input_error_at_offset(path, p, slice + ": repeat run lacks its value byte");
        const std::uint8_t v = bytes[p++];
        for (std::size_t i = 0; i < n; ++i) out[produced++] = v;
      }
    }
    if (produced != slice_size) {
      throw input_error_at_offset(
          path, start,
          slice + " decodes to " + std::to_string(produced) + " voxels, expected " + std::to_string(slice_size));
    }
  }
  volume.update_range();
  volume.description = path;
  return volume;
}

}  // namespace pvr
