#include "pvr/io/height_field_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "pvr/core/error.hpp"

namespace pvr {

void write_esri_ascii(const std::string& path, const HeightField& dem) {
  double lowest = 0;
  for (std::size_t i = 0; i < dem.heights.size(); ++i)
    if (dem.valid[i]) lowest = std::min(lowest, dem.heights[i]);
  const double nodata = lowest > -9999 ? -9999 : std::floor(lowest) - 1;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw InputError(path + ": cannot write the DEM");
  std::fprintf(f.get(), "ncols %d\nnrows %d\nxllcenter %.17g\nyllcenter %.17g\n", dem.width, dem.height, dem.x0,
               dem.y0 - (dem.height - 1) * dem.dy);
  if (dem.dx == dem.dy) std::fprintf(f.get(), "cellsize %.17g\n", dem.dx);
  else std::fprintf(f.get(), "dx %.17g\ndy %.17g\n", dem.dx, dem.dy);
  std::fprintf(f.get(), "NODATA_value %.17g\n", nodata);
  for (int y = 0; y < dem.height; ++y) {
    for (int x = 0; x < dem.width; ++x)
      std::fprintf(f.get(), x + 1 < dem.width ? "%.17g " : "%.17g\n", dem.is_valid(x, y) ? dem.at(x, y) : nodata);
  }
  if (std::ferror(f.get()) || std::fclose(f.release()) != 0)
    throw InputError(path + ": cannot write the DEM (disk full?)");
}

}  // namespace pvr
