// The height field, its window, and the DEM formats' registry (each reader in a file of its own).
#include <algorithm>
#include <cmath>

#include "pvr/core/error.hpp"
#include "pvr/core/memory_limit.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/core/strings.hpp"
#include "pvr/io/height_field.hpp"
#include "pvr/io/procedural_height_field.hpp"

namespace pvr {

std::size_t HeightField::valid_count() const { return std::size_t(std::count(valid.begin(), valid.end(), 1)); }

void HeightField::allocate(int columns, int rows, const std::string& source) {
  if (columns < 1 || rows < 1 || double(columns) * rows > 2e9) {
    throw input_error(source, "grid size " + std::to_string(columns) + "x" + std::to_string(rows) +
                                  " is out of range, expected at least 1x1");
  }
  require_memory(double(columns) * rows * (sizeof(double) + 1),
                 source + ": " + std::to_string(columns) + "x" + std::to_string(rows) + " heights");
  width = columns;
  height = rows;
  heights.assign(std::size_t(columns) * rows, 0.0);
  valid.assign(std::size_t(columns) * rows, 0);
}

void check_height_range(const HeightField& dem, const std::string& source) {
  for (std::size_t i = 0; i < dem.heights.size(); ++i) {
    if (dem.valid[i] && !(std::abs(dem.heights[i]) <= kMaxAbsHeight)) {
      throw input_error(source, "height " + format_real(dem.heights[i]) + " at column " +
                                    std::to_string(i % std::size_t(dem.width)) + ", row " +
                                    std::to_string(i / std::size_t(dem.width)) + " is out of range, expected at most " +
                                    format_real(kMaxAbsHeight) + " in magnitude");
    }
  }
}

namespace {

HeightField procedural(const std::string& spec, const std::string&) { return make_procedural_height_field(spec); }

template <HeightField (*Read)(const std::string&)>
HeightField from_file(const std::string& path, const std::string&) {
  return Read(path);
}

}  // namespace

void set_dem_height(HeightField& hf, std::size_t i, double v, const std::optional<double>& nodata) {
  if (!std::isfinite(v) || (nodata && v == *nodata)) return;
  hf.heights[i] = v;
  hf.valid[i] = 1;
}

HeightField crop_height_field(const HeightField& dem, int c0, int r0, int w, int h) {
  if (c0 < 0 || r0 < 0 || w < 1 || h < 1 || c0 + w > dem.width || r0 + h > dem.height) {
    throw InputError(dem.description + ": the window " + std::to_string(w) + "x" + std::to_string(h) + " at (" +
                     std::to_string(c0) + ", " + std::to_string(r0) + ") leaves the " + std::to_string(dem.width) +
                     "x" + std::to_string(dem.height) + " grid");
  }
  HeightField out;
  out.allocate(w, h,
               dem.description + " [" + std::to_string(w) + "x" + std::to_string(h) + " at " + std::to_string(c0) +
                   "," + std::to_string(r0) + "]");
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      out.heights[out.index(x, y)] = dem.at(c0 + x, r0 + y);
      out.valid[out.index(x, y)] = dem.valid[dem.index(c0 + x, r0 + y)];
    }
  out.dx = dem.dx, out.dy = dem.dy;
  out.x0 = dem.x0 + c0 * dem.dx, out.y0 = dem.y0 - r0 * dem.dy;
  return out;
}

HeightField crop_height_field(const HeightField& dem, const std::string& window) {
  std::vector<int> v;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= window.size(); ++i)
    if (i == window.size() || window[i] == ',') {
      const auto n = parse_integer(window.substr(start, i - start));
      if (!n || *n < -1 || *n > (1ll << 30)) break;
      v.push_back(int(*n));
      start = i + 1;
    }
  if (v.size() != 4) throw InputError("--window: expected C0,R0,W,H (integers), found '" + window + "'");
  return crop_height_field(dem, v[0], v[1], v[2], v[3]);
}

const FormatRegistry<HeightField>& dem_formats() {
  static const FormatRegistry<HeightField> registry(
      "DEM",
      {
          {"procedural DEM",
           {},
           "gen:KIND:WxH[:SEED], KIND fractal, flat, spike, ridge, step, noise or islands",
           0,
           procedural,
           is_procedural_height_field,
           names_procedural_height_field},
          {"ESRI ASCII grid",
           {".asc"},
           "ncols, nrows, corner, cellsize, NODATA_value, then the rows",
           0,
           from_file<read_esri_ascii>,
           {},
           {}},
          {"USGS DEM",
           {".dem"},
           "ASCII A, B (profiles) and C records of 1024 bytes",
           0,
           from_file<read_usgs_dem>,
           {},
           {}},
          {"SRTM tile",
           {".hgt"},
           "1201x1201 or 3601x3601 big-endian int16, -32768 a void",
           0,
           from_file<read_srtm_hgt>,
           {},
           {}},
          {"GeoTIFF",
           {".tif", ".tiff"},
           "the first channel, GDAL's NODATA (through OpenImageIO)",
           0,
           from_file<read_geotiff>,
           {},
           {}},
      },
      "gen:KIND:WxH (or a raw file with a layout)");
  return registry;
}

HeightField read_height_field(const std::string& path) {
  HeightField dem = dem_formats().read(path);
  check_height_range(dem, path);
  return dem;
}

}  // namespace pvr
