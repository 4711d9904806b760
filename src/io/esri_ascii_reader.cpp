// ESRI ASCII grids (.asc): ncols, nrows, the corner or centre, cellsize, NODATA_value, then the rows.
#include <cmath>
#include <map>

#include "dem_reading.hpp"
#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/core/strings.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/header_lines.hpp"
#include "pvr/io/height_field.hpp"

namespace pvr {

HeightField read_esri_ascii(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  HeaderLines header(bytes, path);
  std::map<std::string, std::string> keys;
  std::string line;
  std::uint64_t data_start = 0;
  std::size_t data_line = 0;
  // Header lines are "key value"; the first line starting with a number begins the data.
  while (true) {
    const std::uint64_t line_start = header.offset();
    if (!header.next(line)) throw header.error("truncated: expected the grid values after the header");
    const auto f = HeaderLines::fields(line);
    if (f.empty()) continue;
    if (parse_finite_real(f[0]) || f[0] == "nan" || f[0][0] == '-' ||
        std::isdigit(static_cast<unsigned char>(f[0][0]))) {
      data_start = line_start;
      data_line = header.line_number();
      break;
    }
    if (f.size() != 2) throw header.error("expected 'key value', found '" + line + "'");
    keys[to_lower(f[0])] = f[1];
  }
  const auto need = [&](const std::string& key) -> std::string {
    auto it = keys.find(key);
    if (it == keys.end()) throw input_error(path, "header has no '" + key + "' line");
    return it->second;
  };
  const auto ncols = parse_integer(need("ncols")), nrows = parse_integer(need("nrows"));
  if (!ncols || !nrows || *ncols < 1 || *nrows < 1 || *ncols > kMaxGridSide || *nrows > kMaxGridSide) {
    throw input_error(path, "ncols and nrows must be positive integers up to " + std::to_string(kMaxGridSide) +
                                ", found '" + need("ncols") + "' and '" + need("nrows") + "'");
  }
  // Each height takes a digit and a separator: a header the data cannot fill is refused before allocating.
  check_room(std::uint64_t(*ncols) * std::uint64_t(*nrows), 2.0, bytes.size() - data_start + 1, path,
             "the " + std::to_string(*ncols) + "x" + std::to_string(*nrows) + " heights");
  HeightField hf;
  hf.allocate(int(*ncols), int(*nrows), path);
  std::optional<double> nodata;
  if (keys.count("nodata_value")) {
    nodata = parse_finite_real(keys["nodata_value"]);
    if (!nodata) throw input_error(path, "NODATA_value '" + keys["nodata_value"] + "' is not a number");
  }
  double cell_x = 1, cell_y = 1;
  if (keys.count("cellsize")) {
    const auto c = parse_finite_real(keys["cellsize"]);
    if (!c || !(*c > 0)) throw input_error(path, "cellsize must be a positive number");
    cell_x = cell_y = *c;
  } else if (keys.count("dx") && keys.count("dy")) {
    const auto a = parse_finite_real(keys["dx"]), b = parse_finite_real(keys["dy"]);
    if (!a || !b || !(*a > 0) || !(*b > 0)) throw input_error(path, "dx and dy must be positive numbers");
    cell_x = *a;
    cell_y = *b;
  } else {
    throw input_error(path, "header has no 'cellsize' (or 'dx' and 'dy') line");
  }
  // Corner or centre registration of the lower-left cell.
  const bool centre = keys.count("xllcenter") != 0;
  const auto xll = parse_finite_real(centre ? need("xllcenter") : need("xllcorner"));
  const auto yll = parse_finite_real(keys.count("yllcenter") ? need("yllcenter") : need("yllcorner"));
  if (!xll || !yll) throw input_error(path, "xll/yll corner or centre is not a number");
  hf.dx = cell_x;
  hf.dy = cell_y;
  hf.x0 = *xll + (centre ? 0.0 : 0.5 * cell_x);
  hf.y0 = *yll + (keys.count("yllcenter") ? 0.0 : 0.5 * cell_y) + (hf.height - 1) * cell_y;
  // Values: nrows x ncols numbers, north row first.
  const char* p = reinterpret_cast<const char*>(bytes.data()) + data_start;
  const char* end = reinterpret_cast<const char*>(bytes.data()) + bytes.size();
  std::size_t line_no = data_line;
  const std::size_t count = std::size_t(hf.width) * hf.height;
  std::string token;
  std::size_t last_line = data_line;  // where the last value was: a truncation is reported there
  for (std::size_t i = 0; i < count; ++i) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) line_no += (*p++ == '\n');
    if (p >= end) {
      throw input_error_at_line(path, last_line,
                                "truncated: expected " + std::to_string(count) + " heights (" +
                                    std::to_string(hf.width) + "x" + std::to_string(hf.height) + "), found " +
                                    std::to_string(i));
    }
    const char* start = p;
    while (p < end && !std::isspace(static_cast<unsigned char>(*p))) ++p;
    token.assign(start, p);
    const auto v = parse_finite_real(token);
    if (!v) throw input_error_at_line(path, line_no, "expected a height, found '" + token + "'");
    set_dem_height(hf, i, *v, nodata);
    last_line = line_no;
  }
  while (p < end && std::isspace(static_cast<unsigned char>(*p))) line_no += (*p++ == '\n');
  if (p < end) {
    throw input_error_at_line(
        path, line_no,
        "more values than the header's " + std::to_string(hf.width) + "x" + std::to_string(hf.height) + " grid");
  }
  hf.description = path;
  return hf;
}

}  // namespace pvr
