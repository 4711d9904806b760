#include <algorithm>
#include <bit>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <map>

#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"
#include "pvr/core/memory_limit.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/header_lines.hpp"
#include "pvr/io/oiio_plugin.hpp"
#include "pvr/io/height_field.hpp"
#include "pvr/io/procedural_height_field.hpp"
#include "pvr/io/scalar_type_names.hpp"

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

// No side of a grid beyond what an int indexes (and HeightField::allocate's 2e9 samples bound the product).
constexpr long long kMaxGridSide = 2000000000;

// Heights from a NODATA-able source: a NaN or infinite value is never a height.
void set_height(HeightField& hf, std::size_t i, double v, const std::optional<double>& nodata) {
  if (!std::isfinite(v) || (nodata && v == *nodata)) return;
  hf.heights[i] = v;
  hf.valid[i] = 1;
}


}  // namespace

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
    if (parse_finite_real(f[0]) || f[0] == "nan" || f[0][0] == '-' || std::isdigit(static_cast<unsigned char>(f[0][0]))) {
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
    throw input_error(path, "ncols and nrows must be positive integers up to " + std::to_string(kMaxGridSide) + ", found '" +
                                need("ncols") + "' and '" + need("nrows") + "'");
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
      throw input_error_at_line(path, last_line, "truncated: expected " + std::to_string(count) + " heights (" +
                                                   std::to_string(hf.width) + "x" + std::to_string(hf.height) +
                                                   "), found " + std::to_string(i));
    }
    const char* start = p;
    while (p < end && !std::isspace(static_cast<unsigned char>(*p))) ++p;
    token.assign(start, p);
    const auto v = parse_finite_real(token);
    if (!v) throw input_error_at_line(path, line_no, "expected a height, found '" + token + "'");
    set_height(hf, i, *v, nodata);
    last_line = line_no;
  }
  while (p < end && std::isspace(static_cast<unsigned char>(*p))) line_no += (*p++ == '\n');
  if (p < end) {
    throw input_error_at_line(path, line_no, "more values than the header's " + std::to_string(hf.width) + "x" +
                                                 std::to_string(hf.height) + " grid");
  }
  hf.description = path;
  return hf;
}

namespace {

// Fixed-width fields of a USGS DEM record (1-based byte columns as in the standard).
class DemRecord {
 public:
  DemRecord(const std::vector<std::uint8_t>& bytes, std::uint64_t start, const std::string& path)
      : bytes_(bytes), start_(start), path_(path) {}
  std::string field(int first, int last) const {
    const std::uint64_t a = start_ + std::uint64_t(first - 1), b = start_ + std::uint64_t(last);
    if (b > bytes_.size()) throw input_error_at_offset(path_, a, "truncated: a 1024-byte record ends early");
    return trim(std::string(bytes_.begin() + std::ptrdiff_t(a), bytes_.begin() + std::ptrdiff_t(b)));
  }
  // Fortran reals: D or E exponents.
  double real(int first, int last, const std::string& what) const {
    std::string f = field(first, last);
    std::replace(f.begin(), f.end(), 'D', 'E');
    std::replace(f.begin(), f.end(), 'd', 'e');
    const auto v = parse_finite_real(f);
    if (!v) throw input_error_at_offset(path_, start_ + std::uint64_t(first - 1), "expected a number for " + what + ", found '" + f + "'");
    return *v;
  }
  long long integer(int first, int last, const std::string& what) const {
    const std::string f = field(first, last);
    const auto v = parse_integer(f);
    if (!v) throw input_error_at_offset(path_, start_ + std::uint64_t(first - 1), "expected an integer for " + what + ", found '" + f + "'");
    return *v;
  }

 private:
  const std::vector<std::uint8_t>& bytes_;
  std::uint64_t start_;
  const std::string& path_;
};

}  // namespace

HeightField read_usgs_dem(const std::string& path) {
  constexpr std::uint64_t kRecord = 1024;
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  if (bytes.size() < kRecord) throw input_error(path, "truncated: a USGS DEM starts with a 1024-byte A record");
  const DemRecord a(bytes, 0, path);
  const long long elevation_units = a.integer(535, 540, "elevation units");
  const double dx = a.real(817, 828, "x resolution"), dy = a.real(829, 840, "y resolution"),
               dz = a.real(841, 852, "z resolution");
  const long long profiles = a.integer(859, 864, "number of profiles");
  if (!(dx > 0) || !(dy > 0) || !(dz > 0)) throw input_error_at_offset(path, 816, "spatial resolution must be positive");
  if (profiles < 1 || profiles > 100000) throw input_error_at_offset(path, 858, "number of profiles out of range");
  const double unit = elevation_units == 1 ? 0.3048 : 1.0;  // feet or metres, heights in metres
  struct Profile {
    double x, y;
    std::vector<double> z;  // south to north; NaN = void
  };
  std::vector<Profile> cols;
  std::uint64_t pos = kRecord;
  for (long long p = 0; p < profiles; ++p) {
    const DemRecord b(bytes, pos, path);
    const long long m = b.integer(13, 18, "profile length");
    if (m < 0 || m > 1000000) throw input_error_at_offset(path, pos + 12, "profile " + std::to_string(p + 1) + " length out of range");
    Profile prof{b.real(25, 48, "profile x"), b.real(49, 72, "profile y"), {}};
    const double datum = b.real(73, 96, "local datum");
    // 146 elevations in the profile's first record, 170 in each following one.
    std::uint64_t block = pos;
    int slot = 0, first_col = 145;
    for (long long i = 0; i < m; ++i) {
      const int per_block = block == pos ? 146 : 170;
      if (slot == per_block) {
        block += kRecord;
        slot = 0;
        first_col = 1;
      }
      const DemRecord r(bytes, block, path);
      const int c = first_col + slot * 6;
      const long long e = r.integer(c, c + 5, "elevation");
      prof.z.push_back(e <= -32767 ? std::nan("") : (datum + double(e) * dz) * unit);
      ++slot;
    }
    cols.push_back(std::move(prof));
    pos = block + kRecord;
  }
  // Profiles start at different y: place each on a common grid of rows.
  double y_min = 1e300, y_max = -1e300;
  for (const Profile& c : cols) {
    if (c.z.empty()) continue;
    y_min = std::min(y_min, c.y);
    y_max = std::max(y_max, c.y + dy * double(c.z.size() - 1));
  }
  if (y_min > y_max) throw input_error(path, "no elevations in any profile");
  // Checked in floating point before any integer conversion: profile y's of 1e300
  // give a span no int (nor the memory) can hold.
  const double row_span = std::round((y_max - y_min) / dy);
  if (!std::isfinite(row_span) || row_span + 1 > 2e9 / double(cols.size())) {
    throw input_error(path, "profiles span y from " + format_real(y_min) + " to " + format_real(y_max) +
                                " at y resolution " + format_real(dy) + ": too many rows for a grid");
  }
  // Profiles of a quadrangle start at different y, so the grid holds some voids;
  // one mostly void is a header's lie, to refuse before allocating it.
  std::uint64_t elevations = 0;
  for (const Profile& c : cols) elevations += c.z.size();
  const double cells = double(cols.size()) * (row_span + 1);
  if (cells > double(1 << 21) && cells > 4.0 * double(elevations)) {
    throw input_error(path, "profiles span " + format_real(row_span + 1) + " rows of " + std::to_string(cols.size()) +
                                " profiles, but the file holds " + std::to_string(elevations) +
                                " elevations: expected a grid at most 4 times larger");
  }
  HeightField hf;
  hf.allocate(int(cols.size()), int(row_span) + 1, path);
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const double start_row = (y_max - cols[c].y) / dy;  // row of the profile's southern end
    if (std::abs(start_row - std::round(start_row)) > 1e-3) {
      throw input_error(path, "profile " + std::to_string(c + 1) + " does not start on the grid's rows");
    }
    const long r0 = std::lround(start_row);
    for (std::size_t i = 0; i < cols[c].z.size(); ++i) {
      const long row = r0 - long(i);
      if (row < 0 || row >= hf.height) {
        throw input_error(path, "profile " + std::to_string(c + 1) + " runs off the grid's rows");
      }
      set_height(hf, hf.index(int(c), int(row)), cols[c].z[i], std::nullopt);
    }
  }
  hf.dx = dx;
  hf.dy = dy;
  hf.x0 = cols.front().x;
  hf.y0 = y_max;
  hf.description = path;
  return hf;
}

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
      set_height(hf, i, v, layout.nodata);
    }
  } else {
    Volume as_volume;  // decode_voxels converts integers of any width and byte order
    as_volume.dims = {layout.width, layout.height, 1};
    as_volume.values.assign(hf.heights.size(), 0.0f);
    decode_voxels(bytes, 0, layout.type, layout.order, as_volume, path, true);
    for (std::size_t i = 0; i < hf.heights.size(); ++i) set_height(hf, i, as_volume.values[i], layout.nodata);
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
  const auto type = nrrd_scalar_type(parts[1] == "float32" ? "float" : parts[1] == "float64" ? "double" : parts[1]);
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

HeightField read_srtm_hgt(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  int n = 0;
  for (int side : {1201, 3601}) {
    if (bytes.size() == std::size_t(side) * side * 2) n = side;
  }
  if (n == 0) {
    throw input_error(path, "an SRTM .hgt file holds 1201x1201 or 3601x3601 int16 samples (2884802 or 25934402 bytes), found " +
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

HeightField read_geotiff(const std::string& path) {
  RasterInfo info;
  std::string failed = oiio_plugin().info(path, info);
  if (!failed.empty()) throw input_error(path, failed);
  // Before allocating: the file must be able to hold the pixels (compressed TIFF at most about 1100:1).
  std::error_code ec;
  const std::uint64_t file_bytes = std::filesystem::file_size(path, ec);
  if (info.width < 1 || info.height < 1 || info.depth > 1) throw input_error(path, "expected a 2-D image of at least 1x1 pixels");
  if (!info.integer_or_float) throw input_error(path, "samples of type " + info.type + ", expected integers or floats");
  check_room(std::uint64_t(info.width) * std::uint64_t(info.height), double(info.sample_bytes) / 1100.0, ec ? 0 : file_bytes,
             path, "the " + std::to_string(info.width) + "x" + std::to_string(info.height) + " pixels");
  HeightField hf;
  hf.allocate(info.width, info.height, path);
  std::vector<double> data;
  failed = oiio_plugin().read_heights(path, data);
  if (!failed.empty()) throw input_error(path, failed);
  std::optional<double> nodata;
  if (!info.nodata.empty()) nodata = parse_finite_real(info.nodata);
  for (std::size_t i = 0; i < data.size(); ++i) set_height(hf, i, data[i], nodata);
  hf.description = path;
  return hf;
}

HeightField crop_height_field(const HeightField& dem, int c0, int r0, int w, int h) {
  if (c0 < 0 || r0 < 0 || w < 1 || h < 1 || c0 + w > dem.width || r0 + h > dem.height) {
    throw InputError(dem.description + ": the window " + std::to_string(w) + "x" + std::to_string(h) + " at (" +
                     std::to_string(c0) + ", " + std::to_string(r0) + ") leaves the " + std::to_string(dem.width) + "x" +
                     std::to_string(dem.height) + " grid");
  }
  HeightField out;
  out.allocate(w, h, dem.description + " [" + std::to_string(w) + "x" + std::to_string(h) + " at " + std::to_string(c0) +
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

namespace {

HeightField read_by_extension(const std::string& path) {
  if (is_procedural_height_field(path)) return make_procedural_height_field(path);
  const std::string ext = file_extension(path);
  if (ext == ".asc") return read_esri_ascii(path);
  if (ext == ".dem") return read_usgs_dem(path);
  if (ext == ".hgt") return read_srtm_hgt(path);
  if (ext == ".tif" || ext == ".tiff") return read_geotiff(path);
  throw input_error(path, "unknown DEM format '" + ext + "', expected .asc, .dem, .hgt, .tif (or a raw file with a layout)");
}

}  // namespace

HeightField read_height_field(const std::string& path) {
  HeightField dem = read_by_extension(path);
  check_height_range(dem, path);
  return dem;
}

}  // namespace pvr
