// libFuzzer target: arbitrary bytes through every reader family. The first byte
// picks the family (and so the file's extension); the rest is the file: SLC,
// NRRD, MetaImage, legacy VTK (structured points and unstructured grids), .tet,
// TetGen (.node, with a fixed .ele beside it), PLOT3D (an XYZ file and a Q file
// cut from the same bytes), ESRI ASCII, USGS DEM, SRTM .hgt, raw DEM layouts,
// transfer-function files and lists, TIN feature files, VTK XML (.vti/.pvti and
// .vtu/.pvtu: the XML, base64, zlib blocks, headers, extents, cells; seeded with
// the files VTK wrote, tests/data/vtk_xml), GeoTIFF DEMs (through OpenImageIO).
// Anything but a clean result or a one-line InputError is a bug; allocations a
// file cannot justify trip -rss_limit_mb (and the 512 MiB --max-memory set here).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "pvr/core/error.hpp"
#include "pvr/core/memory_limit.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/io/height_field.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/tin/tin_features.hpp"

namespace {

// The files are written in a directory of this process's own (removed at exit),
// under fixed names ("input.vti" and the files beside it).
std::string g_directory;

std::string temp_path(const std::string& ext) { return g_directory + "/input" + ext; }

void write(const std::string& path, const std::uint8_t* data, std::size_t size) {
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pvr::set_memory_limit(512u << 20);
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp ? tmp : "/tmp") + "/pvr-readers-fuzz-XXXXXX";
  if (!::mkdtemp(pattern.data())) {
    std::perror("pvr-readers-fuzzer: a directory for the inputs");
    std::exit(1);
  }
  g_directory = pattern;
  std::atexit([] { std::filesystem::remove_all(g_directory); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int family = data[0] % 17;
  ++data, --size;
  static const char* kExtensions[] = {".slc", ".nrrd", ".mha", ".vtk", ".vtk",      ".tet", ".node", ".xyz", ".asc",
                                      ".dem", ".hgt",  ".raw", ".tf",  ".features", ".vti", ".vtu",  ".tif"};
  const std::string path = temp_path(kExtensions[family]);
  write(path, data, size);
  try {
    switch (family) {
      case 0:
      case 1:
      case 2:
      case 3: (void)pvr::read_volume(path); break;
      case 4:
      case 5: (void)pvr::read_tet_mesh(path); break;
      case 6: {
        static const std::uint8_t ele[] = "1 4 0\n1 1 2 3 4\n";
        write(temp_path(".ele"), ele, sizeof ele - 1);
        (void)pvr::read_tet_mesh(path);
        break;
      }
      case 7: {
        // The bytes' two halves: the grid and its Q file.
        const std::string q = temp_path(".q");
        write(path, data, size / 2);
        write(q, data + size / 2, size - size / 2);
        (void)pvr::read_plot3d(path, q, "pressure", nullptr, 1 + int(size % 3));
        break;
      }
      case 8:
      case 9:
      case 10:
      case 16: (void)pvr::read_height_field(path); break;
      case 11: {
        const std::string layouts[] = {"4x3:int16:big", "3x3:float32:little:nodata=-1", "2x5:uint8"};
        (void)pvr::read_raw_dem(path, pvr::parse_raw_dem_layout(layouts[size % 3]));
        break;
      }
      case 12:
        (void)pvr::load_transfer_function(path);
        (void)pvr::load_transfer_function(std::string(reinterpret_cast<const char*>(data), size));  // as an inline list
        break;
      case 13: (void)pvr::read_tin_features(path); break;
      case 14: (void)pvr::read_volume(path); break;
      case 15: (void)pvr::read_tet_mesh(path); break;
    }
  } catch (const pvr::InputError& e) {
    // The expected answer to a malformed file: one line naming the file (or a file it names).
    const std::string what = e.what();
    if (what.find('\n') != std::string::npos) __builtin_trap();
    if (family != 12 && what.find(g_directory) == std::string::npos &&
        what.find(": cannot open") == std::string::npos && what.find(": is a directory") == std::string::npos) {
      __builtin_trap();
    }
  }
  return 0;
}
