#include "pvr/scenes/volume_pipeline_job.hpp"

#include "pvr/scenes/scene_decoder.hpp"
#include "pvr/scenes/volume_scene.hpp"

namespace pvr {

int run_volume_pipeline_session(const std::vector<VolumeRenderJob>& jobs, const std::vector<PipelineOptions>& options,
                                const VolumePartitioning& partitioning) {
  std::vector<PipelineRun> runs;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const VolumeSceneSettings settings{jobs[i].settings, partitioning};
    runs.push_back({jobs[i], std::make_shared<VolumeScene>(settings, jobs[i].volume), options[i]});
  }
  return run_pipeline(runs, decode_scene);
}

int run_volume_pipeline_job(const VolumeRenderJob& job, const VolumePartitioning& partitioning,
                            const PipelineOptions& options) {
  return run_volume_pipeline_session({job}, {options}, partitioning);
}

}  // namespace pvr
