// A job's time series and its frames (io/time_series.hpp: SeriesPlan).
#include "pvr/io/series_plan.hpp"
#include "pvr/core/error.hpp"

namespace pvr {

std::optional<SeriesPlan> plan_series(FrameJob& job) {
  if (!is_time_series(job.dataset)) {
    if (!job.time.all()) {
      throw InputError(job.dataset + ": --time and --time-values pick steps of a time series (" +
                       std::string(kTimeSeriesHelp) + "); this is one dataset");
    }
    settle_frames(job, 0);
    return std::nullopt;
  }
  SeriesPlan plan = *series_of(job);
  settle_frames(job, int(plan.steps.size()));
  return plan;
}

std::optional<SeriesPlan> series_of(const FrameJob& job) {
  if (!is_time_series(job.dataset)) return std::nullopt;
  SeriesPlan plan{read_time_series(job.dataset), {}};
  plan.steps = select_steps(plan.series, job.time);
  return plan;
}

}  // namespace pvr
