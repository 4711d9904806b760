#pragma once
// pvrd's log: one line per event on stderr, each saying who speaks
// ("pvrd: session 3: authenticated"), written whole so the lines of concurrent
// session processes never interleave mid-line.
#include <string>

namespace pvr {

class SessionLog {
 public:
  explicit SessionLog(std::string who) : who_(std::move(who)) {}
  void line(const std::string& text) const;
  const std::string& who() const { return who_; }

 private:
  std::string who_;
};

}  // namespace pvr
