#pragma once
// What a job renders of a time series (io/time_series.hpp): one frame a
// selected step, in order. Apart from the series' reader, which knows nothing
// of jobs (its readers are fuzzed without them).
#include <optional>

#include "pvr/core/frame_job.hpp"
#include "pvr/io/time_series.hpp"

namespace pvr {

// What a job renders of a series: one frame a selected step, in order. The
// rotation spans the run (its S,E spread over the steps, so its N must be 1 or
// the number of steps).
struct SeriesPlan {
  TimeSeries series;
  std::vector<std::size_t> steps;  // frame f shows series.steps[steps[f]]
  const TimeStep& step_of_frame(std::size_t f) const { return series.steps[steps[f]]; }
};

// The job's series and its frames, the frame count settled (settle_frames: a
// series' steps); nullopt for a dataset that is not a series (then --time and
// --time-values are refused). Throws InputError for a bad series or selection.
std::optional<SeriesPlan> plan_series(FrameJob& job);
// The series of a job already settled (the pipeline's ranks, from Configure).
std::optional<SeriesPlan> series_of(const FrameJob& job);

}  // namespace pvr
