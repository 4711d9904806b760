// USGS DEM, ASCII: an A record, one B record per south-to-north profile, perhaps a C record, 1024 bytes each.
#include <algorithm>
#include <cmath>
#include <map>

#include "dem_reading.hpp"
#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/core/strings.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/height_field.hpp"

namespace pvr {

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
    if (!v)
      throw input_error_at_offset(path_, start_ + std::uint64_t(first - 1),
                                  "expected a number for " + what + ", found '" + f + "'");
    return *v;
  }
  long long integer(int first, int last, const std::string& what) const {
    const std::string f = field(first, last);
    const auto v = parse_integer(f);
    if (!v)
      throw input_error_at_offset(path_, start_ + std::uint64_t(first - 1),
                                  "expected an integer for " + what + ", found '" + f + "'");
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
  if (!(dx > 0) || !(dy > 0) || !(dz > 0))
    throw input_error_at_offset(path, 816, "spatial resolution must be positive");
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
    if (m < 0 || m > 1000000)
      throw input_error_at_offset(path, pos + 12, "profile " + std::to_string(p + 1) + " length out of range");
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
      set_dem_height(hf, hf.index(int(c), int(row)), cols[c].z[i], std::nullopt);
    }
  }
  hf.dx = dx;
  hf.dy = dy;
  hf.x0 = cols.front().x;
  hf.y0 = y_max;
  hf.description = path;
  return hf;
}

}  // namespace pvr
