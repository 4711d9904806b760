// libFuzzer target: arbitrary bytes as a VTK XML file (.vti/.pvti and
// .vtu/.pvtu readers: the XML, base64, zlib blocks, headers, extents, cells).
// Anything but a clean result or a one-line InputError naming the file is a bug; the
// readers check sizes against the file before allocating, so -rss_limit_mb
// catches an allocation the file could not justify.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "pvr/core/error.hpp"
#include "pvr/io/vtk_xml_image.hpp"
#include "pvr/irregular/vtk_xml_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The readers take paths (pieces name their files): the input goes to a file of its own.
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir ? dir : "/tmp") + "/pvr-vtk-xml-fuzz-" + std::to_string(::getpid()) + ".vtk_xml";
  }();
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  for (int kind = 0; kind < 2; ++kind) {
    try {
      if (kind == 0) (void)pvr::read_vtk_image(path, "");
      else (void)pvr::read_vtk_mesh(path, "");
    } catch (const pvr::InputError& e) {
      // The expected answer to a malformed file: one line naming the file (or the piece file it names).
      const std::string what = e.what();
      if (what.find('\n') != std::string::npos || (what.rfind(path, 0) != 0 && what.find(": cannot open file") == std::string::npos &&
                                                    what.find(": is a directory") == std::string::npos)) {
        __builtin_trap();
      }
    }
  }
  return 0;
}
