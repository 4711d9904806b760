#include "pvr/io/frame_sequence.hpp"

#include <cmath>

#include "pvr/core/frame_path.hpp"
#include "pvr/core/image_size.hpp"
#include "pvr/core/progress.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/json_file.hpp"

namespace pvr {

FrameSequence::FrameSequence(const FrameJob& job, OnFrame on_frame, const SeriesPlan* series)
    : job_(job), on_frame_(std::move(on_frame)), series_(series), angles_(job.rotation.angles()) {
  if (!on_frame_) validate_frame_pattern(job.out_pattern, job.rotation.frames);
  check_image_size(job.width, job.height, "--size");
}

nlohmann::json FrameSequence::run(const RenderFrame& render) const {
  nlohmann::json records = nlohmann::json::array();
  ProgressLine progress("pvr render", !job_.quiet && ProgressLine::stderr_is_terminal());
  const std::size_t n = angles_.size();
  for (std::size_t f = 0; f < n; ++f) {
    const double time = series_ ? series_->step_of_frame(f).time : std::nan("");
    const CameraSpec view = frame_view(job_, int(f), time);
    const std::string detail = "frame " + std::to_string(f + 1) + "/" + std::to_string(n);
    const Progress on_progress = [&](std::size_t done, std::size_t total) {
      progress.update(f * total + done, n * total, detail);
    };
    nlohmann::json record = nlohmann::json::object();
    const Image image = render(int(f), view, on_progress, record);
    std::string path;
    if (on_frame_) {
      on_frame_(int(f), image);
    } else {
      path = format_frame_path(job_.out_pattern, int(f));
      write_image(path, image);
    }
    record["frame"] = f;
    record["angle_degrees"] = angles_[f];
    record["file"] = path;
    if (series_) {
      const TimeStep& step = series_->step_of_frame(f);
      record["step"] = series_->steps[f];
      record["time"] = step.time;
      record["step_files"] = step.files;
    }
    records.push_back(std::move(record));
  }
  progress.finish();
  return records;
}

std::string FrameSequence::files() const {
  const std::string first = format_frame_path(job_.out_pattern, 0);
  return angles_.size() <= 1 ? first : first + " .. " + format_frame_path(job_.out_pattern, int(angles_.size()) - 1);
}

nlohmann::json FrameSequence::series_stats(double read_seconds) const {
  if (!series_) return nullptr;
  nlohmann::json steps = nlohmann::json::array();
  for (std::size_t i : series_->steps) {
    const TimeStep& s = series_->series.steps[i];
    steps.push_back({{"step", i}, {"time", s.time}, {"files", s.files}});
  }
  return {{"spec", series_->series.spec},
          {"how", series_->series.how},
          {"steps_in_series", series_->series.steps.size()},
          {"steps", steps},
          {"read_seconds", read_seconds}};
}

void FrameSequence::write_stats(const std::string& dataset, nlohmann::json settings, nlohmann::json memory_bytes,
                                nlohmann::json frames, nlohmann::json extra) const {
  if (job_.stats_path.empty()) return;
  settings.update(frame_knobs().stats(job_));
  nlohmann::json doc = {{"dataset", dataset},
                        {"image", {job_.width, job_.height}},
                        {"settings", std::move(settings)},
                        {"memory_bytes", std::move(memory_bytes)},
                        {"frames", std::move(frames)}};
  doc.update(extra);
  write_json_file(job_.stats_path, doc);
}

}  // namespace pvr
