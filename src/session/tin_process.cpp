#include "pvr/session/tin_process.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>

#include "pvr/core/error.hpp"
#include "pvr/net/messages.hpp"
#include "pvr/session/tin_request.hpp"

namespace pvr {

TinProcess::TinProcess(const TinJob& request, std::uint32_t request_id, std::uint64_t payload_limit)
    : request_id_(request_id) {
  int ends[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
    throw Error(std::string("socketpair: ") + std::strerror(errno));
  Socket ours(ends[0]), theirs(ends[1]);
  pid_ = fork();
  if (pid_ < 0) throw Error(std::string("fork: ") + std::strerror(errno));
  if (pid_ == 0) {
    ours.reset();
    // Only the pair's end stays open: the client's socket and the renderer's are the session's.
    const unsigned keep = unsigned(theirs.fd());
    if (keep > 3) close_range(3, keep - 1, 0);
    close_range(keep + 1, ~0u, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    signal(SIGTERM, SIG_DFL);
    Connection out(std::move(theirs), payload_limit);
    int code = 0;
    try {
      stream_tin_job(request, out, request_id);
    } catch (const ConnectionClosed&) {
      code = 1;  // the session went away: nobody to tell
    } catch (const std::exception& e) {
      try {
        out.send(
            make_frame(MessageType::Error, request_id, encode_error({ProtocolError::RequestFailed, e.what()}), true));
      } catch (const std::exception&) {}
    }
    _exit(code);  // no atexit handlers, no destructors of the session's objects
  }
  theirs.reset();
  frames_ = std::make_unique<Connection>(std::move(ours), payload_limit);
}

TinProcess::~TinProcess() {
  if (pid_ > 0 && !exited()) {
    kill(pid_, SIGKILL);
    waitpid(pid_, &status_, 0);
  }
}

bool TinProcess::exited() {
  if (exited_) return true;
  if (pid_ > 0 && waitpid(pid_, &status_, WNOHANG) == pid_) exited_ = true;
  return exited_;
}

void TinProcess::wait_exit() {
  if (exited_ || pid_ <= 0) return;
  waitpid(pid_, &status_, 0);
  exited_ = true;
}

std::string TinProcess::exit_description() const {
  if (WIFSIGNALED(status_)) return std::string("killed by signal ") + strsignal(WTERMSIG(status_));
  if (WIFEXITED(status_)) return "exit status " + std::to_string(WEXITSTATUS(status_));
  return "ended";
}

}  // namespace pvr
