#include "pvr/scenes/volume_pipeline_job.hpp"

#include "pvr/scenes/scene_decoder.hpp"
#include "pvr/scenes/volume_scene.hpp"

namespace pvr {

int run_pipeline_session(const std::vector<RenderJob>& jobs, const std::vector<PipelineOptions>& options) {
  std::vector<PipelineRun> runs;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    runs.push_back({jobs[i], std::make_shared<VolumeScene>(jobs[i].settings, jobs[i].volume), options[i]});
  }
  return run_pipeline(runs, decode_scene);
}

int run_pipeline_job(const RenderJob& job, const PipelineOptions& options) {
  return run_pipeline_session({job}, {options});
}

}  // namespace pvr
