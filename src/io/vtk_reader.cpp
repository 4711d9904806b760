// Legacy VTK (.vtk) STRUCTURED_POINTS with one SCALARS array of point data,
// ASCII or BINARY (binary payloads are big-endian by the format's definition).
#include <cctype>
#include <charconv>
#include <cmath>

#include "pvr/core/error.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/header_lines.hpp"
#include "pvr/io/scalar_type_names.hpp"
#include "pvr/io/volume_readers.hpp"

namespace pvr {
namespace {

// ASCII payload: exactly count finite numbers (more may follow: other arrays).
void read_ascii_values(const std::vector<std::uint8_t>& bytes, std::uint64_t offset, std::size_t first_line,
                       Volume& volume, const std::string& path) {
  const char* p = reinterpret_cast<const char*>(bytes.data()) + offset;
  const char* end = reinterpret_cast<const char*>(bytes.data()) + bytes.size();
  std::size_t line = first_line;
  const std::size_t count = volume.voxel_count();
  for (std::size_t i = 0; i < count; ++i) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) {
      if (*p == '\n') ++line;
      ++p;
    }
    if (p >= end) {
      throw input_error_at_line(
          path, line, "truncated: expected " + std::to_string(count) + " scalar values, found " + std::to_string(i));
    }
    double v = 0;
    auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc() || (next < end && !std::isspace(static_cast<unsigned char>(*next)))) {
      const char* stop = p;
      while (stop < end && !std::isspace(static_cast<unsigned char>(*stop)) && stop - p < 20) ++stop;
      throw input_error_at_line(
          path, line,
          "expected a number for scalar value " + std::to_string(i) + ", found '" + std::string(p, stop) + "'");
    }
    if (!std::isfinite(v) || std::abs(v) > 3.0e38) {
      throw input_error_at_line(path, line, "scalar value " + std::to_string(i) + " is not a finite float");
    }
    volume.values[i] = float(v);
    p = next;
  }
  volume.update_range();
}

}  // namespace

Volume read_vtk_structured_points(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  HeaderLines header(bytes, path);
  std::string line;
  if (!header.next(line) || to_lower(line).rfind("# vtk datafile version", 0) != 0) {
    throw header.error("not a legacy VTK file: expected '# vtk DataFile Version x.y'");
  }
  if (!header.next(line)) throw header.error("truncated: expected the title line");
  // Some writers leave blank lines after the title.
  do {
    if (!header.next(line)) throw header.error("truncated: expected ASCII or BINARY");
  } while (trim(line).empty());
  const std::string mode = to_lower(trim(line));
  if (mode != "ascii" && mode != "binary") throw header.error("expected ASCII or BINARY, found '" + line + "'");
  const bool binary = mode == "binary";

  std::optional<glm::ivec3> dims;
  glm::dvec3 spacing{1.0};
  std::optional<long long> point_count;
  std::optional<ScalarType> type;
  bool dataset_seen = false, lookup_seen = false;
  while (!lookup_seen && header.next(line)) {
    const auto f = HeaderLines::fields(line);
    if (f.empty()) continue;
    const std::string key = to_lower(f[0]);
    if (key == "dataset") {
      if (f.size() < 2 || to_lower(f[1]) != "structured_points") {
        throw header.error("dataset '" + (f.size() > 1 ? f[1] : std::string()) +
                           "' is not supported here, expected STRUCTURED_POINTS");
      }
      dataset_seen = true;
    } else if (key == "dimensions") {
      if (f.size() != 4) throw header.error("expected DIMENSIONS nx ny nz");
      dims = header.to_dims(f, 1, "dimension");
    } else if (key == "spacing" || key == "aspect_ratio") {
      if (f.size() != 4) throw header.error("expected " + f[0] + " sx sy sz");
      spacing = header.to_spacing(f, 1, f[0]);
    } else if (key == "origin") {
      // The origin does not change the rendered image: volumes are centred.
    } else if (key == "point_data") {
      if (f.size() != 2) throw header.error("expected POINT_DATA n");
      point_count = header.to_integer(f[1], "POINT_DATA");
    } else if (key == "scalars") {
      if (!point_count) throw header.error("SCALARS before POINT_DATA: only point data is supported");
      if (f.size() < 3) throw header.error("expected SCALARS name type [components]");
      type = vtk_scalar_type(f[2]);
      if (!type)
        throw header.error("unknown scalar type '" + f[2] +
                           "', expected unsigned_char, short, unsigned_short, float, ...");
      if (f.size() > 3 && header.to_integer(f[3], "component count") != 1) {
        throw header.error("only single-component SCALARS are supported");
      }
    } else if (key == "lookup_table") {
      if (!type) throw header.error("LOOKUP_TABLE before SCALARS");
      lookup_seen = true;
    } else if (key == "cell_data" || key == "field" || key == "vectors" || key == "normals" || key == "color_scalars" ||
               key == "tensors" || key == "texture_coordinates") {
      throw header.error("'" + f[0] + "' is not supported: expected POINT_DATA with SCALARS");
    } else {
      throw header.error("unexpected keyword '" + f[0] + "'");
    }
  }
  if (!dataset_seen) throw input_error(path, "no 'DATASET STRUCTURED_POINTS' line");
  if (!dims) throw input_error(path, "no DIMENSIONS line");
  if (!point_count || !type) throw input_error(path, "no POINT_DATA with SCALARS");
  const long long expected = (long long)dims->x * dims->y * dims->z;
  if (*point_count != expected) {
    throw input_error(path, "POINT_DATA " + std::to_string(*point_count) + " does not match DIMENSIONS " +
                                std::to_string(dims->x) + "x" + std::to_string(dims->y) + "x" +
                                std::to_string(dims->z) + " = " + std::to_string(expected));
  }
  if (!lookup_seen) throw input_error_at_line(path, header.line_number(), "truncated: expected LOOKUP_TABLE and data");

  Volume volume;
  set_volume_dims(volume, *dims, path);
  volume.spacing = spacing;
  if (binary) {
    // Later sections (other arrays) may follow the payload, so trailing bytes are allowed.
    decode_voxels(bytes, header.offset(), *type, ByteOrder::Big, volume, path, /*exact_size=*/false);
  } else {
    check_room(volume.voxel_count(), 2.0, bytes.size() - header.offset(), path, "ASCII scalars");
    allocate_voxels(volume, path);
    read_ascii_values(bytes, header.offset(), header.line_number() + 1, volume, path);
  }
  volume.description = path;
  return volume;
}

}  // namespace pvr
