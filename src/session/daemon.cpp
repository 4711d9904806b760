#include "pvr/session/daemon.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <thread>

#include "pvr/net/messages.hpp"
#include "pvr/net/token.hpp"
#include "pvr/session/client_session.hpp"
#include "pvr/session/renderer_process.hpp"
#include "pvr/session/session_log.hpp"

namespace pvr {
namespace {

int g_stop_pipe[2] = {-1, -1};

extern "C" void on_stop_signal(int) {
  const char c = 's';
  (void)!::write(g_stop_pipe[1], &c, 1);
}

// In a session process: end the renderer's process group with us.
extern "C" void on_session_terminate(int signal_number) {
  const pid_t group = g_renderer_group;
  if (group > 0) kill(-group, SIGTERM);
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

void install(int signal_number, void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sigaction(signal_number, &sa, nullptr);
}

// Too many sessions: say so without forking, and without waiting for the client.
void refuse_busy(Socket client, int max_sessions) {
  const std::string why = "pvrd: too many sessions (at most " + std::to_string(max_sessions) + "); try again later";
  const std::vector<std::uint8_t> bytes =
      encode_frame(make_frame(MessageType::Error, 0, encode_error({ProtocolError::RequestFailed, why}), true));
  fcntl(client.fd(), F_SETFL, O_NONBLOCK);
  (void)!::send(client.fd(), bytes.data(), bytes.size(), MSG_NOSIGNAL);
}

}  // namespace

int run_daemon(const DaemonConfig& config) {
  const std::string token_path = config.token_path.empty() ? default_token_path() : config.token_path;
  const std::string token = read_token_file(token_path, true);
  Socket listener = listen_tcp(config.listen);
  const int port = local_port(listener);

  if (pipe2(g_stop_pipe, O_CLOEXEC | O_NONBLOCK) != 0) throw Error(std::string("pipe: ") + std::strerror(errno));
  install(SIGTERM, on_stop_signal);
  install(SIGINT, on_stop_signal);
  install(SIGHUP, on_stop_signal);
  signal(SIGPIPE, SIG_IGN);

  const SessionLog log("pvrd");
  log.line("token file " + token_path + "; at most " + std::to_string(config.max_sessions) +
           " sessions; renderer: " + config.mpirun.front() + " -np N " + config.pvr + " serve");
  std::printf("pvrd: listening on %s:%d\n", config.listen.host.c_str(), port);
  std::fflush(stdout);

  std::map<pid_t, int> sessions;  // pid -> session number
  int next_number = 1;
  bool stopping = false;
  while (!stopping) {
    pollfd fds[2] = {{listener.fd(), POLLIN, 0}, {g_stop_pipe[0], POLLIN, 0}};
    const int rc = ::poll(fds, 2, kAcceptPollMilliseconds);
    int status = 0;
    for (pid_t pid; (pid = waitpid(-1, &status, WNOHANG)) > 0;) {
      auto it = sessions.find(pid);
      if (it == sessions.end()) continue;
      log.line("session " + std::to_string(it->second) + " ended (" + (WIFSIGNALED(status) ? "signal " : "status ") +
               std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status)) + ")");
      sessions.erase(it);
    }
    if (rc <= 0) continue;
    if (fds[1].revents) {
      stopping = true;
      break;
    }
    if (!(fds[0].revents & POLLIN)) continue;
    Socket client(accept_tcp(listener));
    if (!client.valid()) continue;
    if (int(sessions.size()) >= config.max_sessions) {
      log.line("refused a connection: " + std::to_string(sessions.size()) + " sessions running");
      refuse_busy(std::move(client), config.max_sessions);
      continue;
    }
    const int number = next_number++;
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) {
      log.line(std::string("fork failed: ") + std::strerror(errno));
      continue;
    }
    if (pid == 0) {
      listener.reset();
      ::close(g_stop_pipe[0]);
      ::close(g_stop_pipe[1]);
      setpgid(0, 0);
      install(SIGTERM, on_session_terminate);
      install(SIGINT, SIG_IGN);
      install(SIGHUP, SIG_IGN);
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // pvrd killed outright: still end
      if (getppid() != parent) _exit(0);
      log.line("session " + std::to_string(number) + ": connected (process " + std::to_string(int(getpid())) + ")");
      serve_client(std::move(client), config, token, number);
      std::fflush(stderr);
      _exit(0);
    }
    sessions.emplace(pid, number);
  }

  log.line("stopping " + std::to_string(sessions.size()) + " sessions");
  for (const auto& [pid, number] : sessions) kill(pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + kStopGrace;
  while (!sessions.empty() && std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) sessions.erase(pid);
    else std::this_thread::sleep_for(std::chrono::milliseconds(kExitPollMilliseconds));
  }
  for (const auto& [pid, number] : sessions) {
    kill(-pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  log.line("stopped");
  return 0;
}

}  // namespace pvr
