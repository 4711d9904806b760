#include "pvr/session/launcher_report.hpp"

#include <regex>

namespace pvr {

void LauncherReport::take(const std::string& line) {
  static const std::regex died(R"(process rank (\d+) with PID \d+ on node (\S+) exited on signal (\d+) \(([^)]*)\))");
  static const std::regex slots(R"(not enough slots available in the system to satisfy the (\d+))");
  static const std::regex exited(R"(Process name: \[\[\d+,\d+\],(\d+)\])");
  std::smatch m;
  if (rank_death_.empty() && std::regex_search(line, m, died)) {
    rank_death_ =
        "rank " + m[1].str() + " (on node " + m[2].str() + ") died of signal " + m[3].str() + " (" + m[4].str() + ")";
  } else if (std::regex_search(line, m, slots)) {
    slots_wanted_ = std::stol(m[1].str());
  } else if (failed_rank_.empty() && std::regex_search(line, m, exited)) {
    failed_rank_ = "rank " + m[1].str();
  }
}

std::optional<std::string> LauncherReport::summary() const {
  if (!rank_death_.empty()) return "renderer " + rank_death_ + "; mpirun ended the job";
  if (slots_wanted_ > 0) {
    return "mpirun has no slots for " + std::to_string(slots_wanted_) +
           " ranks on this host: add --oversubscribe to pvrd's --mpirun, or ask for fewer -nodes";
  }
  if (!failed_rank_.empty()) return "renderer " + failed_rank_ + " failed; mpirun ended the job";
  return std::nullopt;
}

}  // namespace pvr
