#include "pvr/io/image_io.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"
#include "pvr/io/header_lines.hpp"

namespace pvr {
namespace {

OIIO::ImageBuf rgb_buffer(const Image& image, bool quantize) {
  OIIO::ImageSpec spec(image.width(), image.height(), 3, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buf(spec);
  std::vector<float> rgb(std::size_t(image.width()) * image.height() * 3);
  const auto& px = image.pixels();
  for (std::size_t i = 0; i < px.size(); ++i) {
    const float c[3] = {px[i].r, px[i].g, px[i].b};
    for (int k = 0; k < 3; ++k) rgb[3 * i + k] = quantize ? to_unorm8(c[k]) / 255.0f : c[k];
  }
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, rgb.data());
  return buf;
}

ImageDifference compare_buffers(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b) {
  // Thresholds beyond any difference: we want the statistics, not a verdict.
  const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(a, b, 1e30f, 1e30f);
  if (r.error) throw Error("image comparison failed: " + OIIO::geterror());
  ImageDifference d;
  d.max_abs = r.maxerror;
  d.rms = r.rms_error;
  d.psnr = r.rms_error > 0 ? 20.0 * std::log10(1.0 / r.rms_error) : std::numeric_limits<double>::infinity();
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
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw Error(path + ": no image writer for '" + ext + "' (" + OIIO::geterror() + ")");
  bool ok;
  if (ext == ".exr") {
    OIIO::ImageSpec spec(image.width(), image.height(), 4, OIIO::TypeDesc::FLOAT);
    spec.alpha_channel = 3;
    ok = out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, image.pixels().data());
  } else {
    OIIO::ImageSpec spec(image.width(), image.height(), 3, OIIO::TypeDesc::UINT8);
    const std::vector<std::uint8_t> rgb = image.to_rgb8();
    ok = out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, rgb.data());
  }
  if (!ok) throw Error(path + ": cannot write image: " + out->geterror());
  if (!out->close()) throw Error(path + ": cannot write image: " + out->geterror());
}

void write_rgb8_image(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  Image image(width, height);
  for (std::size_t i = 0; i < image.pixels().size(); ++i) {
    image.pixels()[i] = {rgb[3 * i] / 255.0f, rgb[3 * i + 1] / 255.0f, rgb[3 * i + 2] / 255.0f, 1.0f};
  }
  write_image(path, image);  // to_rgb8 of k/255 gives k back exactly
}

Image read_image(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw input_error(path, "cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const int channels = spec.nchannels;
  if (channels < 3) throw input_error(path, "expected an RGB or RGBA image, found " + std::to_string(channels) + " channels");
  std::vector<float> data(std::size_t(spec.width) * spec.height * channels);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data())) {
    throw input_error(path, "cannot read image: " + in->geterror());
  }
  Image image(spec.width, spec.height);
  for (std::size_t i = 0; i < image.pixels().size(); ++i) {
    const float* p = &data[i * channels];
    image.pixels()[i] = {p[0], p[1], p[2], channels > 3 ? p[3] : 1.0f};
  }
  return image;
}

ImageDifference compare_rgb8(const Image& a, const Image& b) {
  require_same_size(a, b);
  return compare_buffers(rgb_buffer(a, true), rgb_buffer(b, true));
}

ImageDifference compare_float(const Image& a, const Image& b) {
  require_same_size(a, b);
  return compare_buffers(rgb_buffer(a, false), rgb_buffer(b, false));
}

}  // namespace pvr
