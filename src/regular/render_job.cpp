#include "pvr/regular/render_job.hpp"

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/core/progress.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/json_file.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/ray_caster.hpp"

namespace pvr {
namespace {

std::vector<double> parse_numbers(const std::string& text, char separator, const std::string& what) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const auto sep = text.find(separator, start);
    const std::string part = text.substr(start, sep == std::string::npos ? std::string::npos : sep - start);
    const auto v = parse_finite_real(part);
    if (!v) throw InputError(what + ": expected a number, found '" + part + "' in '" + text + "'");
    out.push_back(*v);
    if (sep == std::string::npos) break;
    start = sep + 1;
  }
  return out;
}

}  // namespace

TransferFunction load_transfer_function(const std::string& spec) {
  if (spec.find('{') != std::string::npos) return TransferFunction::parse_list(spec, "--tf list");
  return TransferFunction::read_file(spec);
}

std::vector<double> Rotation::angles() const {
  std::vector<double> out;
  for (int i = 0; i < frames; ++i) out.push_back(start_degrees + (end_degrees - start_degrees) * i / frames);
  return out;
}

Rotation parse_rotation(const std::string& axis, const std::string& range) {
  Rotation r;
  const auto a = parse_numbers(axis, ',', "rotation axis");
  if (a.size() != 3) throw InputError("rotation axis: expected X,Y,Z, found '" + axis + "'");
  r.axis = {a[0], a[1], a[2]};
  if (glm::length(r.axis) == 0.0) throw InputError("rotation axis: must not be 0,0,0");
  const auto colon = range.find(':');
  if (colon == std::string::npos) throw InputError("rotation range: expected S,E:N, found '" + range + "'");
  const auto se = parse_numbers(range.substr(0, colon), ',', "rotation range");
  if (se.size() != 2) throw InputError("rotation range: expected S,E:N, found '" + range + "'");
  const std::string n = range.substr(colon + 1);
  const long long frames = parse_integer(n).value_or(0);
  if (frames < 1 || frames > 1000000) {
    throw InputError("rotation range: frame count N must be an integer in 1..1000000, found '" + n + "'");
  }
  r.start_degrees = se[0];
  r.end_degrees = se[1];
  r.frames = int(frames);
  return r;
}

void validate_frame_pattern(const std::string& pattern, int frames) {
  if (pattern.empty()) throw InputError("--out: empty output pattern");
  int conversions = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < pattern.size() && (pattern[j] == '0' || pattern[j] == '-' || pattern[j] == '+' || pattern[j] == ' ')) ++j;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
    if (j >= pattern.size() || (pattern[j] != 'd' && pattern[j] != 'i') || j - i > 6) {
      throw InputError("--out '" + pattern + "': only one integer conversion such as %d or %03d is allowed");
    }
    ++conversions;
    i = j;
  }
  if (conversions > 1) throw InputError("--out '" + pattern + "': more than one frame-number conversion");
  if (conversions == 0 && frames > 1) {
    throw InputError("--out '" + pattern + "': " + std::to_string(frames) +
                     " frames need a frame-number conversion such as f%03d.png");
  }
}

std::string format_frame_path(const std::string& pattern, int frame) {
  validate_frame_pattern(pattern, 1);
  char buffer[4096];
  // The pattern was checked to hold at most one integer conversion.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
  const int n = std::snprintf(buffer, sizeof buffer, pattern.c_str(), frame);
#pragma GCC diagnostic pop
  if (n < 0 || std::size_t(n) >= sizeof buffer) throw InputError("--out: output path too long");
  return buffer;
}

int run_render_job(const RenderJob& job) {
  job.settings.validate();
  if (!job.on_frame) validate_frame_pattern(job.out_pattern, job.rotation.frames);
  if (job.width < 1 || job.height < 1 || job.width > 16384 || job.height > 16384) {
    throw InputError("--size: width and height must be in 1..16384");
  }
  const TransferFunction tf = load_transfer_function(job.tf);
  const std::shared_ptr<const Volume> volume = job.volume ? job.volume : std::make_shared<const Volume>(read_volume(job.dataset));
  const RayCaster caster(*volume, tf, job.settings);

  nlohmann::json frames = nlohmann::json::array();
  const std::vector<double> angles = job.rotation.angles();
  ProgressLine progress("pvr render", !job.quiet && ProgressLine::stderr_is_terminal());
  for (std::size_t f = 0; f < angles.size(); ++f) {
    CameraSpec spec = job.camera;
    spec.rotation_axis = job.rotation.axis;
    spec.rotation_degrees = angles[f];
    const Camera camera = caster.camera(spec, job.width, job.height);
    FrameStats stats;
    const std::string detail = "frame " + std::to_string(f + 1) + "/" + std::to_string(angles.size());
    const Image image = caster.render(camera, &stats, [&](std::size_t done, std::size_t total) {
      progress.update(f * total + done, angles.size() * total, detail);
    });
    std::string path;
    if (job.on_frame) {
      job.on_frame(int(f), image);
    } else {
      path = format_frame_path(job.out_pattern, int(f));
      write_image(path, image);
    }
    frames.push_back({{"frame", f},
                      {"angle_degrees", angles[f]},
                      {"file", path},
                      {"wall_seconds", stats.wall_seconds},
                      {"cpu_seconds", stats.cpu_seconds},
                      {"rays", stats.rays},
                      {"samples", stats.samples},
                      {"full_supervoxels", stats.full_supervoxels},
                      {"supervoxels", stats.supervoxels},
                      {"rays_terminated_early", stats.rays_terminated_early}});
  }
  progress.finish();

  if (!job.stats_path.empty()) {
    const RenderSettings& s = caster.settings();
    nlohmann::json doc = {
        {"dataset", volume->description},
        {"dims", {volume->dims.x, volume->dims.y, volume->dims.z}},
        {"image", {job.width, job.height}},
        {"settings",
         {{"step", s.step},
          {"presence", s.presence},
          {"supervoxel", s.supervoxel},
          {"exponential", to_string(s.exponential)},
          {"ert", s.ert},
          {"shading", to_string(s.shading)},
          {"reference", s.reference},
          {"projection", job.camera.projection == Projection::Perspective ? "perspective" : "orthographic"}}},
        {"memory_bytes", {{"volume", volume->bytes()}, {"acceleration", caster.bytes()}}},
        {"frames", frames}};
    write_json_file(job.stats_path, doc);
  }
  if (!job.quiet) {
    const std::string first = format_frame_path(job.out_pattern, 0);
    if (angles.size() == 1) {
      std::fprintf(stderr, "pvr: wrote %s\n", first.c_str());
    } else {
      std::fprintf(stderr, "pvr: wrote %zu frames, %s .. %s\n", angles.size(), first.c_str(),
                   format_frame_path(job.out_pattern, int(angles.size()) - 1).c_str());
    }
  }
  return int(angles.size());
}

}  // namespace pvr
