#include "pvr/io/image_io.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"
#include "pvr/core/image_size.hpp"
#include "pvr/io/header_lines.hpp"
#include "pvr/io/oiio_plugin.hpp"

namespace pvr {
namespace {

std::vector<float> rgb_values(const Image& image, bool quantize) {
  std::vector<float> rgb(std::size_t(image.width()) * image.height() * 3);
  const auto& px = image.pixels();
  for (std::size_t i = 0; i < px.size(); ++i) {
    const float c[3] = {px[i].r, px[i].g, px[i].b};
    for (int k = 0; k < 3; ++k) rgb[3 * i + k] = quantize ? to_unorm8(c[k]) / 255.0f : c[k];
  }
  return rgb;
}

ImageDifference compare_values(int width, int height, const std::vector<float>& a, const std::vector<float>& b) {
  ImageDifference d;
  const std::string failed = oiio_plugin().compare(width, height, a.data(), b.data(), d.max_abs, d.rms);
  if (!failed.empty()) throw Error(failed);
  d.psnr = d.rms > 0 ? 20.0 * std::log10(1.0 / d.rms) : std::numeric_limits<double>::infinity();
  return d;
}

void require_same_size(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height()) {
    throw Error("cannot compare images of different sizes " + std::to_string(a.width()) + "x" +
                std::to_string(a.height()) + " and " + std::to_string(b.width()) + "x" + std::to_string(b.height()));
  }
}

}  // namespace

void write_image(const std::string& path, const Image& image) {
  create_parent_directory(path);
  const auto dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : to_lower(path.substr(dot));
  std::string failed;  // the plugin's whole reason, "no image writer for '.xyz' (...)" among them
  if (ext == ".exr") {
    failed = oiio_plugin().write(path, image.width(), image.height(), 4, true, image.pixels().data());
  } else {
    const std::vector<std::uint8_t> rgb = image.to_rgb8();
    failed = oiio_plugin().write(path, image.width(), image.height(), 3, false, rgb.data());
  }
  if (!failed.empty()) throw Error(path + ": " + failed);
}

void write_rgb8_image(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  Image image(width, height);
  for (std::size_t i = 0; i < image.pixels().size(); ++i) {
    image.pixels()[i] = {rgb[3 * i] / 255.0f, rgb[3 * i + 1] / 255.0f, rgb[3 * i + 2] / 255.0f, 1.0f};
  }
  write_image(path, image);  // to_rgb8 of k/255 gives k back exactly
}

Image read_image(const std::string& path) {
  RasterInfo info;
  std::string failed = oiio_plugin().info(path, info);
  if (!failed.empty()) throw input_error(path, failed);
  const int channels = info.channels;
  if (channels < 3)
    throw input_error(path, "expected an RGB or RGBA image, found " + std::to_string(channels) + " channels");
  require_image_memory(info.width, info.height, path);
  std::vector<float> data;
  failed = oiio_plugin().read_float(path, channels, data);
  if (!failed.empty()) throw input_error(path, failed);
  Image image(info.width, info.height);
  for (std::size_t i = 0; i < image.pixels().size(); ++i) {
    const float* p = &data[i * channels];
    image.pixels()[i] = {p[0], p[1], p[2], channels > 3 ? p[3] : 1.0f};
  }
  return image;
}

ImageDifference compare_rgb8(const Image& a, const Image& b) {
  require_same_size(a, b);
  return compare_values(a.width(), a.height(), rgb_values(a, true), rgb_values(b, true));
}

ImageDifference compare_float(const Image& a, const Image& b) {
  require_same_size(a, b);
  return compare_values(a.width(), a.height(), rgb_values(a, false), rgb_values(b, false));
}

}  // namespace pvr
