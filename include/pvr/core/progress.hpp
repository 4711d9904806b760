#pragma once
// A one-line progress indicator on stderr, drawn only when stderr is a
// terminal (so logs and pipes stay clean). Thread-safe; redraws are throttled.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace pvr {

class ProgressLine {
 public:
  explicit ProgressLine(std::string label, bool enabled = stderr_is_terminal());
  ~ProgressLine();

  // Reports `done` of `total` units of the current task.
  void update(std::size_t done, std::size_t total, const std::string& detail = {});
  void finish();

  static bool stderr_is_terminal();

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace pvr
