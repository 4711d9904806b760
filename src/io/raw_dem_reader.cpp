// Raw DEMs: a grid of one element type in one byte order, its layout given as WxH:TYPE[:little|big][:nodata=V].
#include <bit>
#include <cmath>
#include <cstring>

#include "dem_reading.hpp"
#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/core/strings.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/height_field.hpp"
#include "pvr/io/scalar_type_names.hpp"

namespace pvr {

HeightField read_raw_dem(const std::string& path, const RawDemLayout& layout) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  if (layout.width < 1 || layout.height < 1) throw input_error(path, "raw DEM size must be at least 1x1");
  // NaN in a float DEM is a void, not an error: decode integers strictly, floats by hand.
  const std::uint64_t need = std::uint64_t(layout.width) * layout.height * scalar_size(layout.type);
  HeightField hf;
  if (bytes.size() != need) {
    throw input_error(path, (bytes.size() < need ? "truncated: expected " : "size mismatch: expected ") +
                                std::to_string(need) + " bytes of " + std::to_string(layout.width) + "x" +
                                std::to_string(layout.height) + " " + scalar_type_name(layout.type) + ", found " +
                                std::to_string(bytes.size()));
  }
  hf.allocate(layout.width, layout.height, path);
  if (layout.type == ScalarType::F32 || layout.type == ScalarType::F64) {
    const bool swap = (layout.order == ByteOrder::Big) != (std::endian::native == std::endian::big);
    const std::size_t size = scalar_size(layout.type);
    for (std::size_t i = 0; i < hf.heights.size(); ++i) {
      // Swapped as whole words (a reversal of a byte buffer of variable length made GCC 12 warn,
      // falsely, of a 32-byte write: -Wstringop-overflow).
      const auto* at = bytes.data() + i * size;
      double v;
      if (size == 4) {
        std::uint32_t word;
        std::memcpy(&word, at, 4);
        if (swap) word = __builtin_bswap32(word);
        float f;
        std::memcpy(&f, &word, 4);
        v = f;
      } else {
        std::uint64_t word;
        std::memcpy(&word, at, 8);
        if (swap) word = __builtin_bswap64(word);
        std::memcpy(&v, &word, 8);
      }
      set_dem_height(hf, i, v, layout.nodata);
    }
  } else {
    Volume as_volume;  // decode_voxels converts integers of any width and byte order
    as_volume.dims = {layout.width, layout.height, 1};
    as_volume.values.assign(hf.heights.size(), 0.0f);
    decode_voxels(bytes, 0, layout.type, layout.order, as_volume, path, true);
    for (std::size_t i = 0; i < hf.heights.size(); ++i) set_dem_height(hf, i, as_volume.values[i], layout.nodata);
  }
  check_height_range(hf, path);
  hf.description = path;
  return hf;
}

RawDemLayout parse_raw_dem_layout(const std::string& spec) {
  RawDemLayout l;
  const std::vector<std::string> parts = split(spec, ':');
  const auto bad = [&] {
    return InputError("raw DEM layout '" + spec + "': expected WxH:TYPE[:little|big][:nodata=V]");
  };
  if (parts.size() < 2) throw bad();
  const auto x = parts[0].find('x');
  if (x == std::string::npos) throw bad();
  const auto w = parse_integer(parts[0].substr(0, x)), h = parse_integer(parts[0].substr(x + 1));
  if (!w || !h || *w < 1 || *h < 1) throw bad();
  l.width = int(*w);
  l.height = int(*h);
  const auto type = pvr_scalar_type(parts[1]) ? pvr_scalar_type(parts[1]) : nrrd_scalar_type(parts[1]);
  if (!type) throw bad();
  l.type = *type;
  for (std::size_t i = 2; i < parts.size(); ++i) {
    if (parts[i] == "little") l.order = ByteOrder::Little;
    else if (parts[i] == "big") l.order = ByteOrder::Big;
    else if (parts[i].rfind("nodata=", 0) == 0) {
      l.nodata = parse_finite_real(parts[i].substr(7));
      if (!l.nodata) throw bad();
    } else {
      throw bad();
    }
  }
  return l;
}

}  // namespace pvr
