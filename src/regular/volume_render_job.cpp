#include "pvr/regular/volume_render_job.hpp"

#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/stopwatch.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/io/frame_sequence.hpp"
#include "pvr/io/series_plan.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/ray_caster.hpp"

namespace pvr {
namespace {

std::string dims_text(glm::ivec3 d) {
  return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

}  // namespace

int run_volume_render_job(const VolumeRenderJob& given) {
  given.settings.validate();
  VolumeRenderJob job = given;
  std::optional<SeriesPlan> plan;
  if (job.volume) settle_frames(job, 0);  // the data handed in (pvr serve) is one dataset
  else plan = plan_series(job);
  const FrameSequence sequence(job, job.on_frame, plan ? &*plan : nullptr);
  const TransferFunction tf = load_transfer_function(job.tf);
  // A series' steps are read as their frames come; a step is read once however many frames show it.
  std::shared_ptr<const Volume> volume = job.volume;
  std::unique_ptr<RayCaster> caster;
  const TimeStep* shown = nullptr;
  double read_seconds = 0;
  const auto show = [&](std::size_t f) {
    if (caster && (!plan || &plan->step_of_frame(f) == shown)) return 0.0;
    const auto start = std::chrono::steady_clock::now();
    if (plan) {
      shown = &plan->step_of_frame(f);
      auto next = std::make_shared<const Volume>(read_volume_step(*shown, job.array));
      if (volume && next->dims != volume->dims) {
        throw input_error(shown->describe(), "step " + std::to_string(plan->steps[f]) + " of " + plan->series.spec +
                                                 " has " + dims_text(next->dims) +
                                                 " voxels where the steps before have " + dims_text(volume->dims) +
                                                 ": every step must have the same dims");
      }
      caster.reset();
      volume = std::move(next);
    } else if (!volume) {
      volume = std::make_shared<const Volume>(read_volume(job.dataset, job.array));
    }
    caster = std::make_unique<RayCaster>(*volume, tf, job.settings);
    const double seconds = seconds_since(start);
    read_seconds += seconds;
    return seconds;
  };

  const nlohmann::json frames =
      sequence.run([&](int f, const CameraSpec& view, const FrameSequence::Progress& progress, nlohmann::json& record) {
        const double read = show(std::size_t(f));
        VolumeFrameStats stats;
        const Image image = caster->render(caster->camera(view, job.width, job.height), &stats, progress);
        record = {{"wall_seconds", stats.wall_seconds},
                  {"cpu_seconds", stats.cpu_seconds},
                  {"rays", stats.rays},
                  {"samples", stats.samples},
                  {"full_supervoxels", stats.full_supervoxels},
                  {"supervoxels", stats.supervoxels},
                  {"rays_terminated_early", stats.rays_terminated_early},
                  {"rays_in_packets", stats.rays_in_packets}};
        if (plan) record["read_seconds"] = read;  // reading the step and classifying its supervoxels
        return image;
      });

  nlohmann::json extra = {{"dims", {volume->dims.x, volume->dims.y, volume->dims.z}},
                          {"voxel_type", voxel_type_name(volume->type)}};
  if (plan) extra["series"] = sequence.series_stats(read_seconds);
  sequence.write_stats(plan ? plan->series.spec : volume->description, volume_knobs().stats(caster->settings()),
                       {{"volume", volume->bytes()}, {"acceleration", caster->bytes()}}, frames, extra);
  if (!job.quiet) {
    const std::string count = sequence.size() == 1 ? "" : std::to_string(sequence.size()) + " frames, ";
    const std::string steps = plan ? std::to_string(plan->steps.size()) + " steps of " + plan->series.spec + ", " : "";
    std::fprintf(stderr, "pvr: wrote %s%s%s\n", steps.c_str(), count.c_str(), sequence.files().c_str());
  }
  return int(sequence.size());
}

}  // namespace pvr
