#include "pvr/pipeline/pipeline_job.hpp"

#include <mpi.h>

#include <cstdio>

#include "pvr/core/error.hpp"
#include "pvr/io/json_file.hpp"
#include "pvr/pipeline/master.hpp"
#include "pvr/pipeline/performance_model.hpp"
#include "pvr/pipeline/serving_rank.hpp"

namespace pvr {

namespace {

void write_stats(const FrameJob& job, const Master& master, const nlohmann::json& timing, const nlohmann::json& ranks) {
  const PipelineContext& ctx = master.context();
  nlohmann::json doc = {{"dataset", job.dataset},
                        {"image", {job.width, job.height}},
                        {"layout", ctx.layout.describe()},
                        {"timing", timing},
                        {"model", performance_model(ctx, ranks, timing)},
                        {"ranks", ranks}};
  // The pipeline's knobs (tokens, frames in flight, compositing), and the scene's
  // as one process's --stats gives them, its balance also beside the pipeline's.
  doc.update(pipeline_knobs().stats(ctx.options));
  doc["settings"] = ctx.scene->settings_stats();
  if (doc["settings"].contains("balance")) doc["balance"] = doc["settings"]["balance"];
  // Data read in place: what the data-reading rank read to cut it (the master, without a caching rank).
  if (ctx.layout.cache < 0) {
    if (const nlohmann::json reads = ctx.scene->data_reads(); !reads.is_null()) doc["data_reads"] = reads;
  }
  write_json_file(job.stats_path, doc);
}

// Ends the whole job from any rank: no other rank can be left waiting.
[[noreturn]] void abort_job(int rank, const char* what, int code) {
  if (rank == 0) std::fprintf(stderr, "pvr: %s\n", what);
  else std::fprintf(stderr, "pvr: rank %d: %s\n", rank, what);
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace

int run_pipeline(const std::vector<PipelineRun>& runs, const SceneDecoder& decode) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  try {
    if (rank != 0) {
      ServingRank(rank, decode).run();
      return 0;
    }
    Master master;
    for (const PipelineRun& run : runs) {
      master.configure(run.job, run.scene, run.options);
      master.load();
      const nlohmann::json timing = master.render();
      const nlohmann::json ranks = master.finish();
      if (!run.job.stats_path.empty()) write_stats(run.job, master, timing, ranks);
      if (!run.job.quiet) {
        std::fprintf(stderr, "pvr: %d frames; first after %.3f s, then every %.3f s (median)\n",
                     run.job.rotation.frames, timing["first_frame_latency_seconds"].get<double>(),
                     timing["steady_frame_seconds"].get<double>());
      }
    }
    master.quit();
    return 0;
  } catch (const InputError& e) {
    abort_job(rank, e.what(), 2);
  } catch (const std::exception& e) {
    abort_job(rank, e.what(), 1);
  }
}

}  // namespace pvr
