#include "pvr/tin/tin_job.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "pvr/core/error.hpp"
#include "pvr/io/tin_writer.hpp"
#include "pvr/tin/tin_checker.hpp"

namespace pvr {

std::size_t run_tin_job(const TinJob& job) {
  const HeightField dem = job.raw_layout.empty() ? read_height_field(job.dem)
                                                 : read_raw_dem(job.dem, parse_raw_dem_layout(job.raw_layout));
  std::unique_ptr<TinWriter> writer;
  if (!job.out.empty()) writer = std::make_unique<TinWriter>(job.out, dem, job.georef);
  // The checker needs the triangles; they are kept only when statistics are asked for.
  const bool check = !job.stats_path.empty();
  Tin kept;
  const auto start = std::chrono::steady_clock::now();
  const GreedyCutsStats stats = greedy_cuts(dem, job.options, [&](glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
    if (writer) writer->add_triangle(a, b, c);
    if (check) {
      const auto n = std::uint32_t(kept.vertices.size());
      kept.vertices.insert(kept.vertices.end(), {a, b, c});
      kept.triangles.push_back({n, n + 1, n + 2});
    }
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (writer) writer->close();
  if (check) {
    const TinCheck c = check_tin(dem, kept);
    nlohmann::json doc = {
        {"dem", dem.description},
        {"grid", {dem.width, dem.height}},
        {"epsilon", job.options.epsilon},
        {"feasibility", job.options.feasibility == Feasibility::Strong ? "strong" : "weak"},
        {"triangles", stats.triangles},
        {"vertices", writer ? writer->vertex_count() : 0},
        {"seconds", seconds},
        {"peak_polygon_vertices", stats.peak_polygon_vertices},
        {"peak_polygon_bytes", stats.peak_polygon_vertices * sizeof(glm::ivec2)},
        {"operations", {{"ears", stats.ears}, {"bites", stats.bites}, {"splits", stats.splits},
                        {"edge_splits", stats.edge_splits}, {"full_searches", stats.full_searches},
                        {"fallbacks", stats.fallbacks}}},
        {"check", {{"max_error", c.max_error}, {"rms_error", c.rms_error},
                   {"max_error_continuous", c.max_error_continuous}, {"covers_exactly_once", c.covers_exactly_once()},
                   {"uncovered", c.uncovered}, {"overlapped", c.overlapped}, {"t_junctions", c.t_junctions},
                   {"min_angle_degrees", c.min_angle_degrees}, {"slivers", c.slivers},
                   {"min_angle_histogram_5deg", c.min_angle_histogram}}}};
    std::ofstream out(job.stats_path);
    if (!out) throw Error(job.stats_path + ": cannot write stats file");
    out << doc.dump(2) << '\n';
  }
  if (!job.quiet) {
    std::fprintf(stderr, "pvr: %zu triangles from %dx%d samples in %.3f s%s%s\n", stats.triangles, dem.width,
                 dem.height, seconds, job.out.empty() ? "" : ", written to ", job.out.c_str());
  }
  return stats.triangles;
}

}  // namespace pvr
