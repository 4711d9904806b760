#pragma once
// The renderer a pvrd session starts: `mpirun -np N pvr serve --connect ...`
// in a process group of its own (so the whole MPI job can be ended at once),
// with PR_SET_PDEATHSIG so it also ends if its session dies. Its stdout and
// stderr come back through a pipe; the last lines are kept for error reports.
#include <sys/types.h>

#include <deque>
#include <memory>
#include <string>

#include "pvr/net/socket.hpp"
#include "pvr/session/daemon_config.hpp"
#include "pvr/session/launcher_report.hpp"

namespace pvr {

class RendererProcess {
 public:
  // Starts the renderer and waits for its master to connect and authenticate.
  // Throws Error with the renderer's last output when it does not come up.
  RendererProcess(const DaemonConfig& config, int ranks, const std::string& log_prefix);
  ~RendererProcess();  // stop()
  RendererProcess(const RendererProcess&) = delete;
  RendererProcess& operator=(const RendererProcess&) = delete;

  int ranks() const { return ranks_; }
  pid_t pid() const { return pid_; }
  Connection& control() { return *control_; }
  int listener_fd() const { return listener_.fd(); }
  int output_fd() const { return output_.fd(); }

  // A new connection on the listener (the collector's images): authenticated, or null if it is not ours.
  std::unique_ptr<Connection> accept_images();
  void read_output();  // drains the pipe into the log and the tail
  // Has it exited? Then `exit_description()` says how.
  bool exited();
  std::string exit_description() const;
  // CLOSE, then a few seconds' grace, then SIGTERM and SIGKILL to the group.
  void stop();

 private:
  std::unique_ptr<Connection> accept_authenticated(int timeout_ms, const std::string& expected_peer);
  std::string tail() const;

  DaemonConfig config_;
  int ranks_;
  std::string log_prefix_;
  std::string key_;
  Socket listener_;
  Socket output_;
  pid_t pid_ = -1;
  int status_ = 0;
  bool exited_ = false;
  std::unique_ptr<Connection> control_;
  std::deque<std::string> tail_;
  LauncherReport report_;
  std::string partial_line_;
};

// The renderer group a session's SIGTERM handler must end (0: none).
extern volatile pid_t g_renderer_group;

}  // namespace pvr
