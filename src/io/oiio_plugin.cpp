// libpvr_oiio.so: OpenImageIO for PVR (include/pvr/io/oiio_plugin.hpp says why
// it is a plugin). Depends on OpenImageIO and the standard library only, so it
// needs nothing from the program that loads it.
#include "pvr/io/oiio_plugin.hpp"

#include <cctype>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <new>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

namespace {

using OIIO::TypeDesc;

std::string write(const std::string& path, int width, int height, int channels, bool is_float, const void* pixels) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return "no image writer for '" + ext + "' (" + OIIO::geterror() + ")";
  }
  OIIO::ImageSpec spec(width, height, channels, is_float ? TypeDesc::FLOAT : TypeDesc::UINT8);
  if (channels == 4) spec.alpha_channel = 3;
  if (!out->open(path, spec) || !out->write_image(spec.format, pixels)) return "cannot write image: " + out->geterror();
  if (!out->close()) return "cannot write image: " + out->geterror();
  return "";
}

// The reader of the file's extension, opened; nullptr and `why` otherwise.
// OpenImageIO's own open() tries every format it knows when that reader
// refuses the file, and some of them abort the process on bytes they do not
// expect (2.4's RLA reader in seek_subimage, on a damaged TIFF): a file is read
// as what its name says, or refused.
std::unique_ptr<OIIO::ImageInput> open_input(const std::string& path, std::string& why) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  auto in =
      ext.size() > 1 ? OIIO::ImageInput::create(ext.substr(1)) : nullptr;  // "tif": that format's reader, unopened
  if (!in) {
    why = "no image reader for '" + ext + "' (" + OIIO::geterror() + ")";
    return nullptr;
  }
  OIIO::ImageSpec spec;
  if (!in->open(path, spec)) {
    const std::string reason = in->geterror();
    why =
        "cannot read image as " + std::string(in->format_name()) + ": " + (reason.empty() ? OIIO::geterror() : reason);
    return nullptr;
  }
  return in;
}

// Nothing throws across the plugin's table: an exception (OpenImageIO's, or
// an allocation a damaged header asks for) becomes the reason returned.
template <class F>
std::string guarded(const char* failing, F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    return std::string(failing) + ": out of memory";
  } catch (const std::exception& e) {
    return std::string(failing) + ": " + e.what();
  } catch (...) {
    return std::string(failing) + ": an unknown exception in OpenImageIO";
  }
}

bool exact_type(TypeDesc t) {
  for (TypeDesc k : {TypeDesc::UINT8, TypeDesc::INT8, TypeDesc::UINT16, TypeDesc::INT16, TypeDesc::UINT32,
                     TypeDesc::INT32, TypeDesc::HALF, TypeDesc::FLOAT, TypeDesc::DOUBLE})
    if (t == k) return true;
  return false;
}

std::string info(const std::string& path, pvr::RasterInfo& r) {
  std::string why;
  const auto in = open_input(path, why);
  if (!in) return why;
  const OIIO::ImageSpec& spec = in->spec();
  r.width = spec.width, r.height = spec.height, r.depth = spec.depth, r.channels = spec.nchannels;
  r.sample_bytes = int(spec.format.size());
  r.type = spec.format.c_str();
  r.integer_or_float = exact_type(spec.format);
  r.nodata.clear();
  for (const char* name : {"tiff:GDAL_NODATA", "GDAL_NODATA"}) {
    const std::string v = spec.get_string_attribute(name);
    if (!v.empty()) r.nodata = v;
  }
  return "";
}

std::string read_float(const std::string& path, int channels, std::vector<float>& pixels) {
  std::string why;
  const auto in = open_input(path, why);
  if (!in) return why;
  const OIIO::ImageSpec& spec = in->spec();
  pixels.resize(std::size_t(spec.width) * spec.height * channels);
  if (!in->read_image(0, 0, 0, channels, TypeDesc::FLOAT, pixels.data())) return "cannot read image: " + in->geterror();
  return "";
}

template <typename T>
void widen(const std::vector<std::uint8_t>& raw, std::vector<double>& out) {
  for (std::size_t i = 0; i < out.size(); ++i) {
    T v;
    std::memcpy(&v, raw.data() + i * sizeof(T), sizeof(T));
    out[i] = double(v);
  }
}

std::string read_heights(const std::string& path, std::vector<double>& heights) {
  std::string why;
  const auto in = open_input(path, why);
  if (!in) return why;
  const OIIO::ImageSpec& spec = in->spec();
  const TypeDesc type = spec.format;
  if (!exact_type(type)) return std::string("samples of type ") + type.c_str() + ", expected integers or floats";
  heights.assign(std::size_t(spec.width) * spec.height, 0.0);
  const bool floating = type == TypeDesc::HALF || type == TypeDesc::FLOAT || type == TypeDesc::DOUBLE;
  // Floats are converted as usual; integers read in their own type, as
  // OpenImageIO's conversion to float would normalise them (int16 32767 -> 1.0).
  std::vector<std::uint8_t> raw(heights.size() * (floating ? sizeof(double) : type.size()));
  if (!in->read_image(0, 0, 0, 1, floating ? TypeDesc::DOUBLE : type, raw.data()))
    return "cannot read image: " + in->geterror();
  if (floating) widen<double>(raw, heights);
  else if (type == TypeDesc::UINT8) widen<std::uint8_t>(raw, heights);
  else if (type == TypeDesc::INT8) widen<std::int8_t>(raw, heights);
  else if (type == TypeDesc::UINT16) widen<std::uint16_t>(raw, heights);
  else if (type == TypeDesc::INT16) widen<std::int16_t>(raw, heights);
  else if (type == TypeDesc::UINT32) widen<std::uint32_t>(raw, heights);
  else widen<std::int32_t>(raw, heights);
  return "";
}

std::string compare(int width, int height, const float* a, const float* b, double& max_error, double& rms_error) {
  const OIIO::ImageSpec spec(width, height, 3, TypeDesc::FLOAT);
  OIIO::ImageBuf A(spec), B(spec);
  A.set_pixels(OIIO::ROI::All(), TypeDesc::FLOAT, a);
  B.set_pixels(OIIO::ROI::All(), TypeDesc::FLOAT, b);
  // Thresholds beyond any difference: the statistics are wanted, not a verdict.
  const auto r = OIIO::ImageBufAlgo::compare(A, B, 1e30f, 1e30f);
  if (r.error) return "image comparison failed: " + OIIO::geterror();
  max_error = r.maxerror;
  rms_error = r.rms_error;
  return "";
}

const pvr::OiioPlugin kPlugin{
    pvr::kOiioPluginAbi,
    [](const std::string& path, int width, int height, int channels, bool is_float, const void* pixels) {
      return guarded("cannot write image", [&] { return write(path, width, height, channels, is_float, pixels); });
    },
    [](const std::string& path, pvr::RasterInfo& r) {
      return guarded("cannot read image", [&] { return info(path, r); });
    },
    [](const std::string& path, int channels, std::vector<float>& pixels) {
      return guarded("cannot read image", [&] { return read_float(path, channels, pixels); });
    },
    [](const std::string& path, std::vector<double>& heights) {
      return guarded("cannot read image", [&] { return read_heights(path, heights); });
    },
    [](int width, int height, const float* a, const float* b, double& max_error, double& rms_error) {
      return guarded("image comparison failed", [&] { return compare(width, height, a, b, max_error, rms_error); });
    }};

}  // namespace

extern "C" __attribute__((visibility("default"))) const pvr::OiioPlugin* pvr_oiio_plugin() { return &kPlugin; }
