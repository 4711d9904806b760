#pragma once
// OpenImageIO behind a plugin (libpvr_oiio.so), loaded on first use. Linking
// OpenImageIO pulls in some 260 shared libraries whose symbol binding costs
// every process about half a second before main(); most of PVR's processes
// (MPI ranks that render or composite, pvrd, sessions' renderers) never touch
// an image file and so never pay it.
//
// The table below is the plugin's whole interface. It is C++ (one compiler and
// one libstdc++ build both sides), but nothing throws across it: each function
// returns "" or OpenImageIO's reason, and the caller makes the error.
#include <cstdint>
#include <string>
#include <vector>

namespace pvr {

inline constexpr int kOiioPluginAbi = 1;

struct RasterInfo {
  int width = 0, height = 0, depth = 1, channels = 0;
  int sample_bytes = 0;           // of the file's own sample type
  std::string type;               // "uint16", "float", ...
  bool integer_or_float = false;  // a type read_heights can keep exactly
  std::string nodata;             // GDAL's NODATA tag, if any
};

struct OiioPlugin {
  int abi;
  // 8-bit (is_float false) or float pixels, `channels` of them interleaved.
  std::string (*write)(const std::string& path, int width, int height, int channels, bool is_float, const void* pixels);
  std::string (*info)(const std::string& path, RasterInfo& info);
  // The first `channels` channels as float, as OpenImageIO converts (integers normalised).
  std::string (*read_float)(const std::string& path, int channels, std::vector<float>& pixels);
  // The first channel as heights: integers keep their values (not normalised).
  std::string (*read_heights)(const std::string& path, std::vector<double>& heights);
  // OpenImageIO's compare of two float RGB images (width * height * 3 values each).
  std::string (*compare)(int width, int height, const float* a, const float* b, double& max_error, double& rms_error);
};

// The plugin, loaded once (thread-safe). Throws Error naming where it looked
// when libpvr_oiio.so cannot be found or loaded. PVR_OIIO_PLUGIN names it.
const OiioPlugin& oiio_plugin();

}  // namespace pvr

// The plugin's one exported symbol.
extern "C" const pvr::OiioPlugin* pvr_oiio_plugin();
