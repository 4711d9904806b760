#pragma once
// `mpirun -np P pvr render ...`: the MPI pipeline of section 3.3. Rank 0 (the
// master) drives every other rank through actions; see docs/cluster.md. The
// pipeline renders any Scene; scenes/ holds the ones there are.
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "pvr/core/frame_job.hpp"
#include "pvr/pipeline/pipeline_options.hpp"
#include "pvr/pipeline/scene.hpp"

namespace pvr {

// One render of a session: what to draw, how, and with which layout.
struct PipelineRun {
  FrameJob job;
  std::shared_ptr<Scene> scene;
  PipelineOptions options;
};

// Call on every rank of MPI_COMM_WORLD after MPI_Init. Rank 0 renders the runs
// one after another, reconfiguring the clusters between them without
// restarting; the others serve until it says quit, building each run's scene
// with `decode`. Errors on any rank end the whole job with a message and exit
// code 2 (bad input) or 1 (anything else), never a hang. Returns the exit code.
int run_pipeline(const std::vector<PipelineRun>& runs, const SceneDecoder& decode);

// A time series through the pipeline, on the master (run_pipeline's, and pvr
// serve's `render time`): one configuration a partition, configured again from
// a step whose mesh changed. Returns the --stats document: the series, the
// frames' timings (step, time, files), each configuration's ranks.
class Master;
struct SeriesPlan;
nlohmann::json render_series(Master& master, const PipelineRun& run, const SeriesPlan& plan);

}  // namespace pvr
