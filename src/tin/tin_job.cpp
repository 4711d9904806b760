#include "pvr/tin/tin_job.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include <sys/resource.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/file_names.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/io/height_field_writer.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/json_file.hpp"
#include "pvr/io/tin_writer.hpp"
#include "pvr/tin/greedy_insertion.hpp"
#include "pvr/tin/tin_checker.hpp"
#include "pvr/tin/tin_preview.hpp"

namespace pvr {
namespace {

std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * std::size_t(sysconf(_SC_PAGESIZE));
}

std::size_t peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return std::size_t(usage.ru_maxrss) * 1024;
}

TinMethod resolve_decimation_start(const TinJob& job, const GreedyCutsOptions& options) {
  if (job.start == TinMethod::Decimation) throw InputError("--start: decimation cannot start from itself (greedy-cuts or insertion)");
  if (job.start) return *job.start;
  return options.feasibility == Feasibility::Strong || !options.features.empty() ? TinMethod::GreedyCuts : TinMethod::Insertion;
}

std::string epsilon_text(double eps) {
  std::ostringstream s;
  s << eps;
  return s.str();
}

}  // namespace

std::vector<double> parse_hierarchy(const std::string& list) {
  std::vector<double> eps;
  std::stringstream s(list);
  std::string token;
  while (std::getline(s, token, ',')) {
    const auto v = parse_finite_real(token);
    if (!v || *v < 0) throw InputError("--hierarchy: '" + token + "' is not a non-negative number");
    if (!eps.empty() && *v >= eps.back()) throw InputError("--hierarchy: epsilons must decrease, found " + token + " after " + epsilon_text(eps.back()));
    eps.push_back(*v);
  }
  if (eps.empty()) throw InputError("--hierarchy: expected E1,E2,... (decreasing)");
  return eps;
}

std::string hierarchy_path(const std::string& path, double eps) {
  if (path.empty()) return path;
  const std::string stem = file_stem(path);
  return stem + "_e" + epsilon_text(eps) + path.substr(stem.size());
}

std::size_t run_tin_job(const TinJob& job, TinStream* stream) {
  HeightField dem = job.raw_layout.empty() ? read_height_field(job.dem)
                                           : read_raw_dem(job.dem, parse_raw_dem_layout(job.raw_layout));
  if (!job.window.empty()) dem = crop_height_field(dem, job.window);
  if (!job.dem_out.empty()) write_esri_ascii(job.dem_out, dem);
  GreedyCutsOptions options = job.options;
  if (!job.features_path.empty()) {
    options.features = read_tin_features(job.features_path);
    validate_tin_features(options.features, dem);
  }
  const bool decimate = job.method == TinMethod::Decimation;
  const TinMethod made_by = decimate ? resolve_decimation_start(job, options) : job.method;
  if (job.start && !decimate) throw InputError("--start needs --method decimation");
  if (made_by == TinMethod::Insertion && !options.features.empty()) throw InputError("--features needs greedy-cuts (insertion keeps no features)");
  if (made_by == TinMethod::Insertion && decimate && options.feasibility == Feasibility::Strong)
    throw InputError("--feasibility strong needs --start greedy-cuts (insertion makes weakly feasible TINs only)");
  // Decimation makes up for a start's extra triangles: Greedy-Cuts' one weak pass is enough.
  GreedyCutsOptions start_options = options;
  if (decimate) start_options.keep_smaller_strong = false;
  const std::size_t rss_input = resident_bytes();
  const std::vector<double> levels = job.hierarchy.empty() ? std::vector<double>{options.epsilon} : job.hierarchy;
  const bool multi = levels.size() > 1;
  nlohmann::json documents = nlohmann::json::array();
  std::size_t triangles = 0;
  for (double eps : levels) {
    options.epsilon = eps;
    const std::string out = multi ? hierarchy_path(job.out, eps) : job.out;
    const std::string png = multi ? hierarchy_path(job.png_path, eps) : job.png_path;
    std::unique_ptr<TinWriter> writer;
    if (!out.empty()) writer = std::make_unique<TinWriter>(out, dem, job.georef);
    // The checker and the preview need the triangles; they are kept only then.
    const bool want_stats = !job.stats_path.empty() || stream != nullptr;
    const bool check = want_stats && job.check;
    const bool stream_preview = stream && stream->wants_preview();
    const bool keep = check || !png.empty() || stream_preview;
    Tin kept;
    if (stream) stream->begin(dem, eps, documents.size());
    const auto sink = [&](glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
      if (writer) writer->add_triangle(a, b, c);
      if (stream) stream->triangle(a, b, c);
      if (keep) append_triangle(kept, a, b, c);
    };
    const auto start = std::chrono::steady_clock::now();
    GreedyCutsStats gc;
    GreedyInsertionStats gi;
    TinDecimationStats ds;
    std::unique_ptr<TinDecimator> decimator;
    if (decimate) {
      TinDecimationOptions d;
      d.epsilon = eps;
      d.feasibility = options.feasibility;
      d.features = options.features;
      decimator = std::make_unique<TinDecimator>(dem, d);
    }
    const TriangleSink first = decimator ? decimator->sink() : TriangleSink(sink);
    if (made_by == TinMethod::GreedyCuts) gc = greedy_cuts(dem, start_options, first);
    else gi = greedy_insertion(dem, eps, first);
    triangles = made_by == TinMethod::GreedyCuts ? gc.triangles : gi.triangles;
    if (decimator) {
      const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      decimator->set_seconds_budget(std::max(0.0, job.time_budget_seconds - spent));
      ds = decimator->run(sink);
      triangles = ds.triangles;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (writer) writer->close();
    if (!png.empty()) write_image(png, tin_preview(dem, kept));
    if (stream_preview) stream->preview(tin_preview(dem, kept));
    const bool strong = options.feasibility == Feasibility::Strong;
    if (want_stats) {
      const std::size_t peak_rss = peak_resident_bytes();
      nlohmann::json doc = {
          {"dem", dem.description},
          {"grid", {dem.width, dem.height}},
          {"valid_samples", dem.valid_count()},
          {"epsilon", eps},
          {"method", kTinMethodNames.name(job.method)},
          {"feasibility", kFeasibilityNames.name(made_by == TinMethod::Insertion || !strong ? Feasibility::Weak : Feasibility::Strong)},
          {"triangles", triangles},
          {"vertices", writer ? writer->vertex_count() : decimator ? ds.vertices : 0},
          {"seconds", seconds},
          {"input_bytes", dem.heights.size() * (sizeof(double) + sizeof(std::uint8_t))},
          {"peak_rss_beyond_input_bytes", peak_rss > rss_input ? peak_rss - rss_input : 0},
          {"triangles_kept_for_checking", keep}};
      if (decimate) doc["start"] = kTinMethodNames.name(made_by);
      if (made_by == TinMethod::GreedyCuts) {
        doc["working_bytes"] = gc.peak_polygon_bytes;
        doc["peak_polygon_vertices"] = gc.peak_polygon_vertices;
        doc["operations"] = {{"ears", gc.ears}, {"bites", gc.bites}, {"splits", gc.splits},
                             {"edge_splits", gc.edge_splits}, {"thin_bites", gc.thin_bites},
                             {"full_searches", gc.full_searches}, {"fallbacks", gc.fallbacks},
                             {"fallbacks_over_epsilon_at_grid_points", gc.fallbacks_over_epsilon_at_grid_points},
                             {"made_by_strong_pass", gc.made_by_strong_pass}, {"strong_passes", gc.strong_passes}, {"other_pass_triangles", gc.other_pass_triangles},
                             {"worst_fallback_deviation", gc.worst_fallback_deviation}, {"cut_columns", gc.cut_columns}};
      } else {
        doc["working_bytes"] = gi.peak_bytes;
        doc["operations"] = {{"insertions", gi.insertions}};
      }
      if (decimator) {
        doc["working_bytes"] = std::max<std::size_t>(doc["working_bytes"].get<std::size_t>(), ds.peak_bytes);
        doc["decimation"] = {{"triangles_before", ds.triangles_before}, {"vertices_before", ds.vertices_before},
                             {"removed_vertices", ds.removed},
                             {"flips", ds.flips}, {"rounds", ds.rounds}, {"seconds", ds.seconds},
                             {"stopped_by_budget", ds.stopped_by_budget}, {"polygons_too_large", ds.polygons_too_large},
                             {"peak_bytes", ds.peak_bytes}};
      }
      if (check) {
        const TinCheck c = check_tin(dem, kept);
        doc["check"] = {{"max_error", c.max_error}, {"rms_error", c.rms_error},
                        {"max_error_continuous", c.max_error_continuous},
                        {"covers_exactly_once", c.covers_exactly_once()}, {"points", c.points},
                        {"isolated", c.isolated}, {"uncovered", c.uncovered}, {"overlapped", c.overlapped},
                        {"t_junctions", c.t_junctions}, {"unmatched_edges", c.unmatched_edges},
                        {"min_angle_degrees", c.min_angle_degrees}, {"slivers_under_5deg", c.slivers},
                        {"min_angle_histogram_5deg", c.min_angle_histogram}, {"first_problem", c.first_problem}};
        if (!options.features.empty()) {
          const FeatureCheck f = check_tin_features(kept, options.features);
          doc["check"]["features_kept"] = f.ok();
        }
      }
      if (stream) stream->end(doc.dump());
      documents.push_back(doc);
    }
    if (!job.quiet) {
      std::fprintf(stderr, "pvr: eps %s: %zu triangles from %dx%d samples in %.3f s%s%s\n", epsilon_text(eps).c_str(),
                   triangles, dem.width, dem.height, seconds, out.empty() ? "" : ", written to ", out.c_str());
      if (gc.fallbacks > 0 && options.feasibility == Feasibility::Strong) {
        std::fprintf(stderr, "pvr: warning: strong feasibility took %zu least-deviation ears (worst %g over the surface)\n",
                     gc.fallbacks, gc.worst_fallback_deviation);
      }
      if (triangles == 0) std::fprintf(stderr, "pvr: warning: the valid samples span no area: no triangle\n");
    }
  }
  if (!job.stats_path.empty()) {
    write_json_file(job.stats_path, (multi ? documents : documents.front()));
  }
  return triangles;
}

}  // namespace pvr
