#include "pvr/scenes/mesh_pipeline_job.hpp"

#include "pvr/scenes/mesh_scene.hpp"
#include "pvr/scenes/scene_decoder.hpp"

namespace pvr {

int run_mesh_pipeline_job(const MeshRenderJob& job, MeshBalance balance, const PipelineOptions& options) {
  const MeshSceneSettings settings{job.source, job.settings, balance};
  return run_pipeline({{job, std::make_shared<MeshScene>(settings), options}}, decode_scene);
}

}  // namespace pvr
