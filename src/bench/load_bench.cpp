// pvr-load-bench: how long reading a dataset takes, for scripts/bench_vtk_xml.py.
// Each FILE is read `--rounds` times, the files in turn within a round (a noisy
// neighbour slows all alike); prints CSV: file,round,seconds,bytes_held.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "pvr/core/error.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/irregular/mesh_render_job.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Times the readers on the given files"};
  std::vector<std::string> files;
  int rounds = 3;
  app.add_option("files", files, "Volume or mesh files")->required();
  app.add_option("--rounds", rounds, "Reads of each file")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    std::printf("file,round,seconds,bytes_held\n");
    for (int r = 0; r < rounds; ++r) {
      for (const std::string& f : files) {
        const auto start = std::chrono::steady_clock::now();
        const std::size_t bytes = pvr::is_mesh_dataset(f) ? pvr::read_tet_mesh(f).bytes() : pvr::read_volume(f).bytes();
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("%s,%d,%.4f,%zu\n", f.c_str(), r, s, bytes);
        std::fflush(stdout);
      }
    }
  } catch (const pvr::Error& e) {
    std::fprintf(stderr, "pvr-load-bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
