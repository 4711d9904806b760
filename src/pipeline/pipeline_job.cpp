#include "pvr/pipeline/pipeline_job.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "pvr/core/error.hpp"
#include "pvr/core/frame_path.hpp"
#include "pvr/core/progress.hpp"
#include "pvr/core/stopwatch.hpp"
#include "pvr/io/json_file.hpp"
#include "pvr/io/series_plan.hpp"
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
  if (ctx.layout.cache.empty()) {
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

// A time series through one configuration a partition: the first step is read
// and partitioned (by the master or the first caching rank); the later steps are
// read by the data-reading ranks in turn, ahead of the frames, and cut by the
// same trees. A step that cannot keep them (a mesh whose cells or points
// changed) ends the configuration there, and the next one partitions that
// step. Frame f shows step plan.steps[f] at the rotation's f-th angle.
nlohmann::json render_series(Master& master, const PipelineRun& run, const SeriesPlan& plan) {
  const std::vector<double> angles = run.job.rotation.angles();
  if (run.options.image_uplink.empty() && !run.options.discard)
    validate_frame_pattern(run.job.out_pattern, int(angles.size()));
  const auto start = std::chrono::steady_clock::now();
  nlohmann::json frames = nlohmann::json::array(), partitions = nlohmann::json::array(), ranks;
  std::vector<double> done;
  double load_seconds = 0;
  std::size_t first = 0;
  while (first < angles.size()) {
    FrameJob job = run.job;
    const std::size_t left = angles.size() - first;
    job.time.from = run.job.time.from + (long long)first;
    job.rotation.start_degrees = angles[first];
    job.rotation.end_degrees = run.job.rotation.end_degrees;  // the frames left keep their angles
    job.rotation.frames = int(left);
    job.first_frame = int(first);
    master.configure(job, run.scene, run.options);
    master.load();
    const nlohmann::json timing = master.render();
    ranks = master.finish();
    const double offset = done.empty() ? 0.0 : done.back();
    load_seconds += timing["load_seconds"].get<double>();
    std::size_t rendered = 0;
    for (const nlohmann::json& t : timing["frames"]) {
      const std::size_t f = first + t["frame"].get<std::size_t>();
      const TimeStep& step = plan.step_of_frame(f);
      nlohmann::json record = t;
      record["frame"] = f;
      record["step"] = plan.steps[f];
      record["time"] = step.time;
      record["step_files"] = step.files;
      record["done_seconds"] = offset + timing["load_seconds"].get<double>() + t["done_seconds"].get<double>();
      done.push_back(record["done_seconds"].get<double>());
      frames.push_back(std::move(record));
      ++rendered;
    }
    partitions.push_back(
        {{"first_frame", first}, {"frames", rendered}, {"load_seconds", timing["load_seconds"]}, {"ranks", ranks}});
    PVR_CHECK(rendered > 0, "a configuration of a series rendered no frame");
    first += rendered;
  }
  std::vector<double> intervals;
  for (std::size_t i = 1; i < done.size(); ++i) intervals.push_back(done[i] - done[i - 1]);
  std::sort(intervals.begin(), intervals.end());
  const double steady = intervals.empty() ? 0.0 : intervals[intervals.size() / 2];
  const PipelineContext& ctx = master.context();
  nlohmann::json doc = {{"dataset", plan.series.spec},
                        {"image", {run.job.width, run.job.height}},
                        {"layout", ctx.layout.describe()},
                        {"series",
                         {{"spec", plan.series.spec},
                          {"how", plan.series.how},
                          {"steps_in_series", plan.series.steps.size()},
                          {"partitions", partitions.size()},  // configurations: one a change of the mesh
                          {"configurations", partitions}}},
                        {"timing",
                         {{"frames", frames},
                          {"load_seconds", load_seconds},
                          {"total_seconds", seconds_since(start)},
                          {"first_frame_latency_seconds", done.empty() ? 0.0 : done[0]},
                          {"steady_frame_seconds", steady}}},
                        {"ranks", ranks}};
  doc.update(pipeline_knobs().stats(ctx.options));
  doc["settings"] = ctx.scene->settings_stats();
  return doc;
}

namespace {

void report_series(const PipelineRun& run, const SeriesPlan& plan, const nlohmann::json& doc) {
  if (!run.job.stats_path.empty()) write_json_file(run.job.stats_path, doc);
  if (!run.job.quiet) {
    const std::size_t partitions = doc["series"]["partitions"];
    std::fprintf(stderr,
                 "pvr: %zu steps of %s (%zu partition%s); first frame after %.3f s, then every %.3f s (median)\n",
                 doc["timing"]["frames"].size(), plan.series.spec.c_str(), partitions, partitions == 1 ? "" : "s",
                 doc["timing"]["first_frame_latency_seconds"].get<double>(),
                 doc["timing"]["steady_frame_seconds"].get<double>());
  }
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
    for (const PipelineRun& given : runs) {
      PipelineRun run = given;
      if (const std::optional<SeriesPlan> plan = plan_series(run.job)) {
        report_series(run, *plan, render_series(master, run, *plan));
        continue;
      }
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
