#include "pvr/regular/volume_render_job.hpp"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/io/frame_sequence.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/regular/ray_caster.hpp"

namespace pvr {

int run_volume_render_job(const VolumeRenderJob& job) {
  job.settings.validate();
  const FrameSequence sequence(job, job.on_frame);
  const TransferFunction tf = load_transfer_function(job.tf);
  const std::shared_ptr<const Volume> volume =
      job.volume ? job.volume : std::make_shared<const Volume>(read_volume(job.dataset, job.array));
  const RayCaster caster(*volume, tf, job.settings);

  const nlohmann::json frames =
      sequence.run([&](int, const CameraSpec& view, const FrameSequence::Progress& progress, nlohmann::json& record) {
        VolumeFrameStats stats;
        const Image image = caster.render(caster.camera(view, job.width, job.height), &stats, progress);
        record = {{"wall_seconds", stats.wall_seconds},
                  {"cpu_seconds", stats.cpu_seconds},
                  {"rays", stats.rays},
                  {"samples", stats.samples},
                  {"full_supervoxels", stats.full_supervoxels},
                  {"supervoxels", stats.supervoxels},
                  {"rays_terminated_early", stats.rays_terminated_early},
                  {"rays_in_packets", stats.rays_in_packets}};
        return image;
      });

  sequence.write_stats(
      volume->description, volume_knobs().stats(caster.settings()),
      {{"volume", volume->bytes()}, {"acceleration", caster.bytes()}}, frames,
      {{"dims", {volume->dims.x, volume->dims.y, volume->dims.z}}, {"voxel_type", voxel_type_name(volume->type)}});
  if (!job.quiet) {
    const std::string count = sequence.size() == 1 ? "" : std::to_string(sequence.size()) + " frames, ";
    std::fprintf(stderr, "pvr: wrote %s%s\n", count.c_str(), sequence.files().c_str());
  }
  return int(sequence.size());
}

}  // namespace pvr
