#include "pvr/session/renderer_process.hpp"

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
#include <filesystem>
#include <thread>

#include "pvr/net/messages.hpp"
#include "pvr/net/token.hpp"
#include "pvr/pipeline/image_uplink.hpp"
#include "pvr/session/session_log.hpp"

namespace pvr {

volatile pid_t g_renderer_group = 0;

namespace {

constexpr std::size_t kTailLines = 20;

std::string connect_back_host(const std::string& listen_host) {
  if (listen_host != "0.0.0.0") return listen_host;
  char name[256] = {0};
  return gethostname(name, sizeof name - 1) == 0 ? name : "127.0.0.1";
}

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

RendererProcess::RendererProcess(const DaemonConfig& config, int ranks, const std::string& log_prefix)
    : config_(config), ranks_(ranks), log_prefix_(log_prefix), key_(random_hex(16)) {
  listener_ = listen_tcp({config.listen.host, 0});
  const Endpoint back{connect_back_host(config.listen.host), local_port(listener_)};
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) throw Error(std::string("pipe: ") + std::strerror(errno));
  output_ = Socket(pipe_fds[0]);
  Socket write_end(pipe_fds[1]);

  std::vector<std::string> argv = config.mpirun;
  argv.push_back("-np");
  argv.push_back(std::to_string(ranks));
  const std::string launcher = std::filesystem::path(config.mpirun.front()).filename();
  if (launcher == "mpirun" || launcher == "mpiexec") {
    argv.push_back("-x");  // OpenMPI: hand the session key to every rank
    argv.push_back(kSessionKeyVariable);
  }
  argv.insert(argv.end(), {config.pvr, "serve", "--connect", back.text()});
  if (!config.max_memory.empty()) argv.insert(argv.end(), {"--max-memory", config.max_memory});
  std::vector<char*> c_argv;
  for (std::string& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  std::string command;
  for (const std::string& a : argv) command += (command.empty() ? "" : " ") + a;
  SessionLog(log_prefix_).line("starting the renderer: " + command);

  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) throw Error(std::string("fork: ") + std::strerror(errno));
  if (pid_ == 0) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(1);
    signal(SIGTERM, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);
    const int null_fd = ::open("/dev/null", O_RDONLY);
    dup2(null_fd, 0);
    dup2(write_end.fd(), 1);
    dup2(write_end.fd(), 2);
    setenv(kSessionKeyVariable, key_.c_str(), 1);
    execvp(c_argv[0], c_argv.data());
    SessionLog(log_prefix_).line(std::string("cannot run ") + c_argv[0] + ": " + std::strerror(errno));
    _exit(127);
  }
  setpgid(pid_, pid_);  // also here: whichever runs first
  g_renderer_group = pid_;
  write_end.reset();
  fcntl(output_.fd(), F_SETFL, O_NONBLOCK);

  // Wait for the master, reading the renderer's output and watching it die.
  const double deadline = now_seconds() + config.renderer_start_timeout_ms / 1000.0;
  while (!control_) {
    if (exited()) throw Error("the renderer exited before it connected (" + exit_description() + ")");
    if (now_seconds() > deadline) {
      stop();
      const auto summary = report_.summary();
      throw Error("the renderer did not connect within " + std::to_string(config.renderer_start_timeout_ms / 1000) +
                  " s" +
                  (summary          ? ": " + *summary
                   : tail().empty() ? ""
                                    : ": " + tail()));
    }
    pollfd fds[2] = {{listener_.fd(), POLLIN, 0}, {output_.fd(), POLLIN, 0}};
    if (::poll(fds, 2, kPollMilliseconds) <= 0) continue;
    if (fds[1].revents) read_output();
    if (fds[0].revents & POLLIN) control_ = accept_authenticated(config.handshake_timeout_ms, "pvr serve control");
  }
}

RendererProcess::~RendererProcess() { stop(); }

std::unique_ptr<Connection> RendererProcess::accept_authenticated(int timeout_ms, const std::string& expected_peer) {
  Socket s(accept_tcp(listener_));
  if (!s.valid()) return nullptr;
  auto c = std::make_unique<Connection>(std::move(s), config_.payload_limit);
  try {
    const auto hello = c->receive(timeout_ms);
    const auto auth = hello ? c->receive(timeout_ms) : std::nullopt;
    if (!hello || !auth || hello->type != MessageType::Hello || auth->type != MessageType::Auth) return nullptr;
    if (!same_secret(decode_text(*auth), key_)) return nullptr;
    if (decode_hello(*hello).peer.rfind(expected_peer, 0) != 0) return nullptr;
    return c;
  } catch (const Error&) {
    return nullptr;  // not our renderer: ignore it
  }
}

std::unique_ptr<Connection> RendererProcess::accept_images() {
  return accept_authenticated(config_.handshake_timeout_ms, "pvr serve images");
}

void RendererProcess::read_output() {
  char buffer[4096];
  while (true) {
    const ssize_t n = ::read(output_.fd(), buffer, sizeof buffer);
    if (n <= 0) break;
    partial_line_.append(buffer, std::size_t(n));
    std::size_t nl;
    while ((nl = partial_line_.find('\n')) != std::string::npos) {
      const std::string line = partial_line_.substr(0, nl);
      partial_line_.erase(0, nl + 1);
      SessionLog(log_prefix_).line("renderer: " + line);
      tail_.push_back(line);
      report_.take(line);
      if (tail_.size() > kTailLines) tail_.pop_front();
    }
  }
}

std::string RendererProcess::tail() const {
  std::string out;
  for (const std::string& l : tail_) {
    if (l.find_first_not_of(" \t-") == std::string::npos) continue;  // mpirun's rulers
    out += (out.empty() ? "" : " | ") + l;
  }
  return out;
}

bool RendererProcess::exited() {
  if (exited_) return true;
  if (pid_ <= 0) return false;
  if (waitpid(pid_, &status_, WNOHANG) == pid_) {
    exited_ = true;
    g_renderer_group = 0;
    read_output();
    kill(-pid_, SIGKILL);  // ranks mpirun may have left behind
  }
  return exited_;
}

std::string RendererProcess::exit_description() const {
  std::string how = WIFEXITED(status_)     ? "exit status " + std::to_string(WEXITSTATUS(status_))
                    : WIFSIGNALED(status_) ? std::string("killed by signal ") + strsignal(WTERMSIG(status_))
                                           : "ended";
  // mpirun's messages, understood, rather than its wording (the log keeps that).
  if (const auto summary = report_.summary()) return how + ": " + *summary;
  const std::string t = tail();
  return how + (t.empty() ? "" : ": " + t);
}

void RendererProcess::stop() {
  if (pid_ <= 0 || exited()) return;
  if (control_) {
    try {
      control_->send(make_frame(MessageType::Close, 0, {}));
    } catch (const Error&) {}
  }
  // Grace for a clean MPI shutdown, then the whole group.
  const auto wait_for = [&](double seconds) {
    const double end = now_seconds() + seconds;
    while (now_seconds() < end) {
      if (exited()) return true;
      read_output();
      std::this_thread::sleep_for(std::chrono::milliseconds(kExitPollMilliseconds));
    }
    return exited();
  };
  if (wait_for(control_ ? 2.0 : 0.0)) return;
  kill(-pid_, SIGTERM);
  if (wait_for(3.0)) return;
  kill(-pid_, SIGKILL);
  waitpid(pid_, &status_, 0);
  exited_ = true;
  g_renderer_group = 0;
}

}  // namespace pvr
