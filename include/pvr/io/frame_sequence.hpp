#pragma once
// The frame loop every render job runs (volumes and meshes alike): one view per
// angle of the rotation, one progress line over all frames, each image written
// to its frame's path (or handed on), and each frame's statistics gathered.
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "pvr/core/camera.hpp"
#include "pvr/core/frame_job.hpp"
#include "pvr/core/image.hpp"
#include "pvr/io/series_plan.hpp"

namespace pvr {

class FrameSequence {
 public:
  using Progress = std::function<void(std::size_t done, std::size_t total)>;
  // Renders frame `frame` seen from `view`, reporting its own progress, and fills
  // `record` with what it measured.
  using RenderFrame =
      std::function<Image(int frame, const CameraSpec& view, const Progress& progress, nlohmann::json& record)>;
  // Where a finished image goes instead of a file (pvr serve); empty: its file.
  using OnFrame = std::function<void(int frame, const Image& image)>;

  // Checks the output pattern against the frame count (unless images are handed on) and the image size.
  // With a series' plan, each frame's record says its step, time and file.
  FrameSequence(const FrameJob& job, OnFrame on_frame = {}, const SeriesPlan* series = nullptr);

  std::size_t size() const { return angles_.size(); }
  // Every frame in order; the records, each with its frame, angle and file added.
  nlohmann::json run(const RenderFrame& render) const;
  // "out/f000.png", or "out/f000.png .. out/f071.png".
  std::string files() const;
  // Writes the job's --stats document (when it asks for one), alike for every
  // kind of data: {"dataset", "image", "settings" (the frame knobs' and the
  // caster's, as their tables give them), "memory_bytes", "frames"} and the
  // kind's own keys in `extra`.
  // The series' part of --stats: {"spec", "how", "steps" (each selected step's
  // index, time and files), "read_seconds"}.
  nlohmann::json series_stats(double read_seconds) const;
  void write_stats(const std::string& dataset, nlohmann::json settings, nlohmann::json memory_bytes,
                   nlohmann::json frames, nlohmann::json extra = nlohmann::json::object()) const;

 private:
  const FrameJob& job_;
  OnFrame on_frame_;
  const SeriesPlan* series_;
  std::vector<double> angles_;
};

}  // namespace pvr
