#pragma once
// Image files through OpenImageIO (its plugin, io/oiio_plugin.hpp): PNG (8-bit
// RGB over black) or EXR (float, premultiplied RGBA), chosen by extension; and
// image comparison (OpenImageIO's compare).
#include <string>

#include "pvr/core/image.hpp"

namespace pvr {

// Writes by extension: .png/.jpg/.tif... as 8-bit RGB, .exr as float RGBA.
// Creates missing parent directories. Throws Error on failure.
void write_image(const std::string& path, const Image& image);

// Writes RGB8 pixels (row-major, 3 bytes a pixel) by extension.
void write_rgb8_image(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);

// Reads any OIIO-readable file into premultiplied RGBA (RGB files get alpha 1).
Image read_image(const std::string& path);

struct ImageDifference {
  double max_abs = 0;  // largest per-channel difference
  double rms = 0;      // root mean square over all RGB channels
  double psnr = 0;     // dB, against a peak of 1 (inf when identical)
};

// RGB difference of the two images as 8-bit images would show them (values k/255).
ImageDifference compare_rgb8(const Image& a, const Image& b);
// RGB difference of the float images themselves.
ImageDifference compare_float(const Image& a, const Image& b);

}  // namespace pvr
