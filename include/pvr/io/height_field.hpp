#pragma once
// A digital elevation model: heights on a regular grid, with a mask of valid
// samples (NODATA is never a height). Row 0 is the file's first row (the
// northernmost for every format read here); column 0 the westernmost.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pvr/core/format_registry.hpp"
#include "pvr/io/binary_data.hpp"

namespace pvr {

struct HeightField {
  int width = 0, height = 0;    // columns, rows
  std::vector<double> heights;  // row-major; unspecified where invalid
  std::vector<std::uint8_t> valid;
  // Map coordinates of the centre of sample (0, 0) and the spacing; rows go south.
  double x0 = 0, y0 = 0, dx = 1, dy = 1;
  std::string description;

  std::size_t index(int column, int row) const { return std::size_t(row) * width + column; }
  double at(int column, int row) const { return heights[index(column, row)]; }
  bool is_valid(int column, int row) const { return valid[index(column, row)] != 0; }
  // The DEM as a surface: square (x, y) is split by its (x, y)-(x+1, y+1) diagonal
  // into the upper triangle (x,y),(x+1,y),(x+1,y+1) and the lower one
  // (x,y),(x+1,y+1),(x,y+1); a triangle is valid when its three samples are.
  bool grid_triangle_valid(int x, int y, bool upper) const {
    if (x < 0 || y < 0 || x >= width - 1 || y >= height - 1) return false;
    if (!is_valid(x, y) || !is_valid(x + 1, y + 1)) return false;
    return upper ? is_valid(x + 1, y) : is_valid(x, y + 1);
  }
  std::size_t valid_count() const;
  void allocate(int columns, int rows, const std::string& source);  // all invalid
};

// Heights are multiplied by products of grid coordinates (up to 2^63) in the
// simplifiers' error arithmetic: beyond this magnitude those products overflow.
constexpr double kMaxAbsHeight = 1e280;
// Throws InputError naming `source` when a valid height lies beyond kMaxAbsHeight.
void check_height_range(const HeightField& dem, const std::string& source);

// The readers, each in a file of its own (src/io/*_reader.cpp).
HeightField read_esri_ascii(const std::string& path);  // .asc: ncols, nrows, ..., NODATA_value
HeightField read_usgs_dem(const std::string& path);    // .dem: USGS ASCII, A/B(/C) records of 1024 bytes
HeightField read_srtm_hgt(const std::string& path);    // .hgt: 1201² or 3601² big-endian int16, -32768 void

struct RawDemLayout {
  int width = 0, height = 0;
  ScalarType type = ScalarType::I16;
  ByteOrder order = ByteOrder::Little;
  std::optional<double> nodata;
};
HeightField read_raw_dem(const std::string& path, const RawDemLayout& layout);
// "WxH:TYPE[:little|big][:nodata=V]", TYPE one of int8 uint8 int16 uint16 int32 uint32 float32 float64.
RawDemLayout parse_raw_dem_layout(const std::string& spec);

HeightField read_geotiff(const std::string& path);  // .tif/.tiff through OpenImageIO, first channel

// The window of `columns` x `rows` samples from (column0, row0), map coordinates
// kept; throws InputError when it leaves the grid.
HeightField crop_height_field(const HeightField& dem, int column0, int row0, int columns, int rows);
// "C0,R0,W,H" (the --window option).
HeightField crop_height_field(const HeightField& dem, const std::string& window);

// Every DEM format read by name, one row each (raw files come with their layout: read_raw_dem).
const FormatRegistry<HeightField>& dem_formats();
// By its format; the heights checked against kMaxAbsHeight.
HeightField read_height_field(const std::string& path);

}  // namespace pvr
