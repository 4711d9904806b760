// GeoTIFF (and any TIFF) DEMs through OpenImageIO (the plugin): the first channel, its GDAL NODATA.
#include <filesystem>

#include "dem_reading.hpp"
#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/io/binary_data.hpp"
#include "pvr/io/height_field.hpp"
#include "pvr/io/oiio_plugin.hpp"

namespace pvr {

HeightField read_geotiff(const std::string& path) {
  RasterInfo info;
  std::string failed = oiio_plugin().info(path, info);
  if (!failed.empty()) throw input_error(path, failed);
  // Before allocating: the file must be able to hold the pixels (compressed TIFF at most about 1100:1).
  std::error_code ec;
  const std::uint64_t file_bytes = std::filesystem::file_size(path, ec);
  if (info.width < 1 || info.height < 1 || info.depth > 1)
    throw input_error(path, "expected a 2-D image of at least 1x1 pixels");
  if (!info.integer_or_float) throw input_error(path, "samples of type " + info.type + ", expected integers or floats");
  check_room(std::uint64_t(info.width) * std::uint64_t(info.height), double(info.sample_bytes) / 1100.0,
             ec ? 0 : file_bytes, path,
             "the " + std::to_string(info.width) + "x" + std::to_string(info.height) + " pixels");
  HeightField hf;
  hf.allocate(info.width, info.height, path);
  std::vector<double> data;
  failed = oiio_plugin().read_heights(path, data);
  if (!failed.empty()) throw input_error(path, failed);
  std::optional<double> nodata;
  if (!info.nodata.empty()) nodata = parse_finite_real(info.nodata);
  for (std::size_t i = 0; i < data.size(); ++i) set_dem_height(hf, i, data[i], nodata);
  hf.description = path;
  return hf;
}

}  // namespace pvr
