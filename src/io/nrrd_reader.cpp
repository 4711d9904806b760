// NRRD (teem's "nearly raw raster data"): a text header of "field: value"
// lines ending at a blank line, then the raw payload (attached, .nrrd) or a
// "data file:" naming a separate raw file (detached, .nhdr).
#include <cmath>

#include "pvr/core/error.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/header_lines.hpp"
#include "pvr/io/scalar_type_names.hpp"
#include "pvr/io/volume_readers.hpp"

namespace pvr {

Volume read_nrrd(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  HeaderLines header(bytes, path);
  std::string line;
  if (!header.next(line) || line.rfind("NRRD000", 0) != 0 || line.size() != 8) {
    throw header.error("not a NRRD file: expected a first line 'NRRD0001'..'NRRD0005'");
  }
  std::optional<ScalarType> type;
  std::optional<ByteOrder> order;
  int dimension = 0;
  std::optional<glm::ivec3> sizes;
  glm::dvec3 spacing{1.0};
  std::string encoding = "raw", data_file;
  long long byte_skip = 0, line_skip = 0;

  bool blank_seen = false;
  while (header.next(line)) {
    if (line.empty()) {
      blank_seen = true;
      break;
    }
    if (line[0] == '#') continue;
    if (line.find(":=") != std::string::npos) continue;  // key/value pairs carry no layout
    const auto colon = line.find(": ");
    if (colon == std::string::npos) throw header.error("expected 'field: value', found '" + line + "'");
    const std::string field = to_lower(trim(line.substr(0, colon)));
    const std::string value = trim(line.substr(colon + 2));
    const auto f = HeaderLines::fields(value);
    if (field == "type") {
      type = nrrd_scalar_type(value);
      if (!type)
        throw header.error("unknown type '" + value +
                           "', expected an integer or float type such as uchar, short, ushort, float");
    } else if (field == "dimension") {
      dimension = int(header.to_integer(value, "dimension"));
      if (dimension != 3) throw header.error("dimension " + value + " is not supported, expected 3");
    } else if (field == "sizes") {
      if (f.size() != 3) throw header.error("expected 3 sizes, found " + std::to_string(f.size()));
      sizes = header.to_dims(f, 0, "size");
    } else if (field == "spacings") {
      if (f.size() != 3) throw header.error("expected 3 spacings, found " + std::to_string(f.size()));
      spacing = header.to_spacing(f, 0, "spacing");
    } else if (field == "space directions") {
      // "(a,b,c) (d,e,f) (g,h,i)": each axis' spacing is its vector's length.
      if (f.size() != 3) throw header.error("expected 3 space direction vectors");
      for (int a = 0; a < 3; ++a) {
        std::string v = f[a];
        if (v.size() < 2 || v.front() != '(' || v.back() != ')')
          throw header.error("expected '(x,y,z)', found '" + v + "'");
        v = v.substr(1, v.size() - 2);
        double len2 = 0;
        int parts = 0;
        for (std::size_t start = 0; start <= v.size(); ++parts) {
          const auto comma = v.find(',', start);
          const double c = header.to_real(
              v.substr(start, comma == std::string::npos ? std::string::npos : comma - start), "space direction");
          len2 += c * c;
          if (comma == std::string::npos) break;
          start = comma + 1;
        }
        if (parts != 2) throw header.error("space direction '" + f[a] + "' needs 3 components");
        spacing[a] = std::sqrt(len2);
        if (!(spacing[a] > 0)) throw header.error("space direction '" + f[a] + "' has zero length");
      }
    } else if (field == "encoding") {
      encoding = to_lower(value);
      if (encoding != "raw") throw header.error("encoding '" + value + "' is not supported, expected raw");
    } else if (field == "endian") {
      const std::string e = to_lower(value);
      if (e == "little") order = ByteOrder::Little;
      else if (e == "big") order = ByteOrder::Big;
      else throw header.error("endian '" + value + "', expected little or big");
    } else if (field == "data file" || field == "datafile") {
      if (f.empty() || value == "LIST" || f.size() > 1)
        throw header.error("data file '" + value + "': only a single file name is supported");
      data_file = value;
    } else if (field == "byte skip" || field == "byteskip") {
      byte_skip = header.to_integer(value, "byte skip");
      if (byte_skip < -1) throw header.error("byte skip must be -1 or non-negative");
    } else if (field == "line skip" || field == "lineskip") {
      line_skip = header.to_integer(value, "line skip");
      if (line_skip < 0) throw header.error("line skip must be non-negative");
    }
  }
  if (!type) throw input_error(path, "header has no 'type:' field");
  if (dimension == 0) throw input_error(path, "header has no 'dimension:' field");
  if (!sizes) throw input_error(path, "header has no 'sizes:' field");
  if (scalar_size(*type) > 1 && !order)
    throw input_error(path, "header has no 'endian:' field, needed for " + scalar_type_name(*type));

  Volume volume;
  set_volume_dims(volume, *sizes, path);
  volume.spacing = spacing;

  std::string data_path = path;
  std::vector<std::uint8_t> detached;
  std::uint64_t offset = header.offset();
  if (!data_file.empty()) {
    data_path = join_path(directory_of(path), data_file);
    detached = read_detached_data(path, "data file", data_file, data_path);
    offset = 0;
  } else if (!blank_seen) {
    throw input_error_at_line(path, header.line_number(),
                              "header ends without the blank line that precedes attached data");
  }
  const std::vector<std::uint8_t>& data = data_file.empty() ? bytes : detached;
  HeaderLines skipper(data, data_path, offset);
  for (long long i = 0; i < line_skip; ++i) {
    if (!skipper.next(line)) throw input_error(data_path, "truncated: fewer lines than 'line skip' asks to skip");
  }
  offset = payload_offset(data, skipper.offset(), byte_skip, std::uint64_t(volume.voxel_count()) * scalar_size(*type),
                          data_path);
  decode_voxels(data, offset, *type, order.value_or(ByteOrder::Little), volume, data_path, /*exact_size=*/true);
  volume.description = path;
  return volume;
}

}  // namespace pvr
