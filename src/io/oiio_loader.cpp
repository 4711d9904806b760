// Finds and loads libpvr_oiio.so (include/pvr/io/oiio_plugin.hpp): beside the
// program or library holding this code (bin/../lib, lib/pvr/..), else where the
// build put it, unless PVR_OIIO_PLUGIN names it.
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#include "pvr/core/error.hpp"
#include "pvr/io/oiio_plugin.hpp"

namespace pvr {
namespace {

constexpr const char* kPluginName = "libpvr_oiio.so";

std::vector<std::string> candidates() {
  std::vector<std::string> out;
  if (const char* named = std::getenv("PVR_OIIO_PLUGIN")) {
    out.push_back(named);
    return out;
  }
  Dl_info self{};
  if (dladdr(reinterpret_cast<void*>(&oiio_plugin), &self) && self.dli_fname) {
    // A relative name is the program's own, as it was started: relative to the
    // directory it started in, which need not be the current one.
    std::error_code ec;
    std::filesystem::path file = self.dli_fname;
    if (file.is_relative()) file = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::filesystem::path dir = std::filesystem::absolute(file).parent_path();
    out.push_back((dir.parent_path() / "lib" / kPluginName).string());
    out.push_back((dir / kPluginName).string());
    out.push_back((dir.parent_path() / kPluginName).string());
  }
#ifdef PVR_OIIO_PLUGIN_PATH
  out.push_back(PVR_OIIO_PLUGIN_PATH);
#endif
  return out;
}

const OiioPlugin* load(std::string& why) {
  for (const std::string& path : candidates()) {
    if (!std::filesystem::exists(path)) {
      why += (why.empty() ? "" : ", ") + path;
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      why = path + ": " + dlerror();
      return nullptr;
    }
    using Entry = const OiioPlugin* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "pvr_oiio_plugin"));
    const OiioPlugin* plugin = entry ? entry() : nullptr;
    if (!plugin || plugin->abi != kOiioPluginAbi) {
      why = path + ": not a PVR OpenImageIO plugin of this version (rebuild PVR)";
      return nullptr;
    }
    return plugin;
  }
  why = "not found (looked for " + why + ")";
  return nullptr;
}

}  // namespace

const OiioPlugin& oiio_plugin() {
  static std::once_flag once;
  static const OiioPlugin* plugin = nullptr;
  static std::string why;
  std::call_once(once, [] { plugin = load(why); });
  if (!plugin) throw Error(std::string("image files need ") + kPluginName + " (OpenImageIO): " + why);
  return *plugin;
}

}  // namespace pvr
