#include "pvr/regular/render_job.hpp"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/image_size.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/core/progress.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/json_file.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/ray_caster.hpp"

namespace pvr {

int run_render_job(const RenderJob& job) {
  job.settings.validate();
  if (!job.on_frame) validate_frame_pattern(job.out_pattern, job.rotation.frames);
  check_image_size(job.width, job.height, "--size");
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
