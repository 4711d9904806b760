// SRTM .hgt tiles: 1201x1201 or 3601x3601 big-endian int16, -32768 a void, the corner in the file name.
#include "dem_reading.hpp"
#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/height_field.hpp"

namespace pvr {

HeightField read_srtm_hgt(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  int n = 0;
  for (int side : {1201, 3601}) {
    if (bytes.size() == std::size_t(side) * side * 2) n = side;
  }
  if (n == 0) {
    throw input_error(
        path, "an SRTM .hgt file holds 1201x1201 or 3601x3601 int16 samples (2884802 or 25934402 bytes), found " +
                  std::to_string(bytes.size()) + " bytes");
  }
  RawDemLayout layout{n, n, ScalarType::I16, ByteOrder::Big, -32768.0};
  HeightField hf = read_raw_dem(path, layout);
  // The name gives the south-west corner: N40W105.hgt.
  const std::string name = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  const double step = 1.0 / (n - 1);
  hf.dx = hf.dy = step;
  if (name.size() >= 7 && (name[0] == 'N' || name[0] == 'S') && (name[3] == 'E' || name[3] == 'W')) {
    const auto lat = parse_integer(name.substr(1, 2)), lon = parse_integer(name.substr(4, 3));
    if (lat && lon) {
      const double south = name[0] == 'N' ? double(*lat) : -double(*lat);
      hf.x0 = name[3] == 'E' ? double(*lon) : -double(*lon);
      hf.y0 = south + 1.0;
    }
  }
  return hf;
}

}  // namespace pvr
