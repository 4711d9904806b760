#include "pvr/session/session_log.hpp"

#include <unistd.h>

namespace pvr {

void SessionLog::line(const std::string& text) const {
  const std::string whole = who_ + ": " + text + "\n";
  // One write(2) per line: atomic for pipes up to PIPE_BUF, unbuffered, safe after fork.
  for (std::size_t done = 0; done < whole.size();) {
    const ssize_t n = ::write(STDERR_FILENO, whole.data() + done, whole.size() - done);
    if (n <= 0) return;
    done += std::size_t(n);
  }
}

}  // namespace pvr
