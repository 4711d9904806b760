#pragma once
// What mpirun's own multi-line messages mean for a session, in one line that
// names the rank or the fix: a rank that died ("mpirun noticed that process
// rank 2 ... exited on signal 9 (Killed)"), or ranks mpirun had no slots for.
// Fed every line of the renderer's output, since the telling line may come
// long before the tail a report keeps.
#include <optional>
#include <string>

namespace pvr {

class LauncherReport {
 public:
  void take(const std::string& line);
  // The one-line explanation, when a known message was seen.
  std::optional<std::string> summary() const;

 private:
  std::string rank_death_;   // "rank 2 (on node vm) died of signal 9 (Killed)"
  long slots_wanted_ = 0;    // from "not enough slots ... to satisfy the N slots"
  std::string failed_rank_;  // "rank 3 exited with status 1" (mpirun's "process rank N ... exited")
};

}  // namespace pvr
