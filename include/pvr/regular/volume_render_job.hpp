#pragma once
// `pvr render`: a dataset, a transfer function, a view or rotation
// animation, and where the frames go. The program's main only parses
// arguments into a VolumeRenderJob and calls run_volume_render_job().
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pvr/core/frame_job.hpp"
#include "pvr/core/frame_path.hpp"
#include "pvr/core/image.hpp"
#include "pvr/core/transfer_function.hpp"
#include "pvr/core/volume.hpp"
#include "pvr/regular/volume_render_settings.hpp"

namespace pvr {

// A volume's job: the shared part plus the ray caster's knobs.
struct VolumeRenderJob : FrameJob {
  VolumeRenderSettings settings;
  // When set, each finished frame goes here instead of to a file (pvr serve),
  // and out_pattern is not used.
  std::function<void(int frame, const Image& image)> on_frame;
  // The dataset already read (pvr serve keeps it between renders); null: read it.
  std::shared_ptr<const Volume> volume;
};

// Renders every frame and writes images (and stats). Returns the number of frames.
int run_volume_render_job(const VolumeRenderJob& job);

}  // namespace pvr
