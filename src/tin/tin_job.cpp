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
#include "pvr/core/stopwatch.hpp"
#include "pvr/io/height_field_writer.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/json_file.hpp"
#include "pvr/io/tin_writer.hpp"
#include "pvr/tin/tin_checker.hpp"
#include "pvr/tin/tin_preview.hpp"
#include "pvr/tin/tin_simplifier.hpp"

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

std::string epsilon_text(double eps) {
  std::ostringstream s;
  s << eps;
  return s.str();
}

// The brute-force checker's verdict on a level's TIN, as --stats has it.
nlohmann::json check_stats(const HeightField& dem, const Tin& tin, const TinFeatures& features) {
  const TinCheck c = check_tin(dem, tin);
  nlohmann::json check = {{"max_error", c.max_error},
                          {"rms_error", c.rms_error},
                          {"max_error_continuous", c.max_error_continuous},
                          {"covers_exactly_once", c.covers_exactly_once()},
                          {"points", c.points},
                          {"isolated", c.isolated},
                          {"uncovered", c.uncovered},
                          {"overlapped", c.overlapped},
                          {"t_junctions", c.t_junctions},
                          {"unmatched_edges", c.unmatched_edges},
                          {"min_angle_degrees", c.min_angle_degrees},
                          {"slivers_under_5deg", c.slivers},
                          {"min_angle_histogram_5deg", c.min_angle_histogram},
                          {"first_problem", c.first_problem}};
  if (!features.empty()) check["features_kept"] = check_tin_features(tin, features).ok();
  return check;
}

}  // namespace

std::vector<double> parse_hierarchy(const std::string& list, const std::string& option) {
  std::vector<double> eps;
  std::stringstream s(list);
  std::string token;
  while (std::getline(s, token, ',')) {
    const auto v = parse_finite_real(token);
    if (!v || *v < 0) throw InputError(option + ": '" + token + "' is not a non-negative number");
    if (!eps.empty() && *v >= eps.back())
      throw InputError(option + ": epsilons must decrease, found " + token + " after " + epsilon_text(eps.back()));
    eps.push_back(*v);
  }
  if (eps.empty()) throw InputError(option + ": expected E1,E2,... (decreasing)");
  return eps;
}

std::string hierarchy_path(const std::string& path, double eps) {
  if (path.empty()) return path;
  const std::string stem = file_stem(path);
  return stem + "_e" + epsilon_text(eps) + path.substr(stem.size());
}

std::size_t run_tin_job(const TinJob& job, TinStream* stream) {
  check_tin_levels(job, false);
  HeightField dem =
      job.raw_layout.empty() ? read_height_field(job.dem) : read_raw_dem(job.dem, parse_raw_dem_layout(job.raw_layout));
  if (!job.window.empty()) dem = crop_height_field(dem, job.window);
  if (!job.dem_out.empty()) write_esri_ascii(job.dem_out, dem);
  TinOptions options;
  options.feasibility = job.feasibility;
  if (!job.features_path.empty()) {
    options.features = read_tin_features(job.features_path);
    validate_tin_features(options.features, dem);
  }
  const std::unique_ptr<TinSimplifier> simplifier = make_tin_simplifier(job, options);
  const std::size_t rss_input = resident_bytes();
  const bool multi = job.epsilons.size() > 1;
  nlohmann::json documents = nlohmann::json::array();
  std::size_t triangles = 0;
  for (double eps : job.epsilons) {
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
    const TinMade made = simplifier->make(dem, options, job.time_budget_seconds, sink);
    triangles = made.triangles;
    const double seconds = seconds_since(start);
    if (writer) writer->close();
    if (!png.empty()) write_image(png, tin_preview(dem, kept));
    if (stream_preview) stream->preview(tin_preview(dem, kept));
    if (want_stats) {
      const std::size_t peak_rss = peak_resident_bytes();
      nlohmann::json doc = {{"dem", dem.description},
                            {"grid", {dem.width, dem.height}},
                            {"valid_samples", dem.valid_count()},
                            {"epsilon", eps},
                            {"method", kTinMethodNames.name(job.method)},
                            {"feasibility", kFeasibilityNames.name(made.feasibility)},
                            {"triangles", triangles},
                            {"vertices", writer ? writer->vertex_count() : made.vertices},
                            {"seconds", seconds},
                            {"input_bytes", dem.heights.size() * (sizeof(double) + sizeof(std::uint8_t))},
                            {"peak_rss_beyond_input_bytes", peak_rss > rss_input ? peak_rss - rss_input : 0},
                            {"triangles_kept_for_checking", keep},
                            {"working_bytes", made.working_bytes}};
      doc.update(made.stats);
      if (check) doc["check"] = check_stats(dem, kept, options.features);
      if (stream) stream->end(doc.dump());
      documents.push_back(doc);
    }
    if (!job.quiet) {
      std::fprintf(stderr, "pvr: eps %s: %zu triangles from %dx%d samples in %.3f s%s%s\n", epsilon_text(eps).c_str(),
                   triangles, dem.width, dem.height, seconds, out.empty() ? "" : ", written to ", out.c_str());
      for (const std::string& w : made.warnings) std::fprintf(stderr, "pvr: warning: %s\n", w.c_str());
      if (triangles == 0) std::fprintf(stderr, "pvr: warning: the valid samples span no area: no triangle\n");
    }
  }
  if (!job.stats_path.empty()) {
    write_json_file(job.stats_path, (multi ? documents : documents.front()));
  }
  return triangles;
}

}  // namespace pvr
