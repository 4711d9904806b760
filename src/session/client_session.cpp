#include "pvr/session/client_session.hpp"

#include <unistd.h>

#include <poll.h>

#include <cstdio>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "pvr/core/camera_path.hpp"
#include "pvr/net/messages.hpp"
#include "pvr/net/token.hpp"
#include "pvr/pipeline/cluster_layout.hpp"
#include "pvr/session/renderer_process.hpp"
#include "pvr/session/session_log.hpp"
#include "pvr/session/session_settings.hpp"
#include "pvr/session/tin_process.hpp"
#include "pvr/session/tin_request.hpp"

namespace pvr {
namespace {

class ClientSession {
 public:
  ClientSession(Socket client, const DaemonConfig& config, const std::string& token, int number)
      : client_(std::move(client), config.payload_limit),
        config_(config),
        token_(token),
        log_("pvrd: session " + std::to_string(number)),
        number_(number) {}

  void run() {
    if (!handshake()) return;
    log_.line("authenticated");
    while (client_.open()) {
      poll_once();
      if (renderer_ && renderer_->exited()) renderer_died();
    }
    renderer_.reset();
  }

 private:
  struct PendingRender {
    std::uint32_t frames = 0, relayed = 0;
    std::optional<Frame> reply;  // held until every image is relayed
  };

  bool handshake() {
    try {
      const auto hello = client_.receive(config_.handshake_timeout_ms);
      if (!hello) return refuse(ProtocolError::AuthenticationFailed, "no HELLO within the handshake timeout");
      if (hello->type != MessageType::Hello)
        return refuse(ProtocolError::MalformedPayload, "expected HELLO, found " + to_string(hello->type));
      const HelloMessage h = decode_hello(*hello);
      if (h.lowest > kProtocolVersion || h.highest < kProtocolVersion) {
        return refuse(ProtocolError::VersionMismatch, "pvrd speaks protocol version " +
                                                          std::to_string(kProtocolVersion) + "; the client offers " +
                                                          std::to_string(h.lowest) + ".." + std::to_string(h.highest));
      }
      client_.send(make_frame(MessageType::Hello, hello->request_id,
                              encode_hello({kProtocolVersion, kProtocolVersion, "pvrd"}), true));
      const auto auth = client_.receive(config_.handshake_timeout_ms);
      if (!auth) return refuse(ProtocolError::AuthenticationFailed, "no AUTH within the handshake timeout");
      if (auth->type != MessageType::Auth)
        return refuse(ProtocolError::AuthenticationFailed, "expected AUTH, found " + to_string(auth->type));
      if (!same_secret(decode_text(*auth), token_)) {
        return refuse(ProtocolError::AuthenticationFailed, "authentication failed: wrong token", auth->request_id);
      }
      // The host tells pvrsh whether its relative paths name files pvrd can see.
      char host[256] = {0};
      if (gethostname(host, sizeof host - 1) != 0) host[0] = 0;
      reply_text(MessageType::Status, auth->request_id,
                 nlohmann::json{{"authenticated", true}, {"session", number_}, {"host", host}}.dump());
      return true;
    } catch (const ProtocolFailure& e) {
      return refuse(e.code(), e.what());
    } catch (const Error& e) {
      log_.line(std::string("handshake ended: ") + e.what());
      return false;
    }
  }

  bool refuse(ProtocolError code, const std::string& why, std::uint32_t id = 0) {
    log_.line("refused: " + why);
    client_.fail(code, why, id);
    return false;
  }

  void reply_text(MessageType type, std::uint32_t id, const std::string& text) {
    client_.send(make_frame(type, id, encode_text(text), true));
  }
  void reply_error(std::uint32_t id, const std::string& text, ProtocolError code = ProtocolError::RequestFailed) {
    client_.send(make_frame(MessageType::Error, id, encode_error({code, text}), true));
  }

  // Frames already read into a decoder (a peer that sent several at once, say
  // AUTH then IMAGE) would never make their socket readable again: handle them first.
  void handle_buffered() {
    while (client_.open()) {
      const auto f = client_.buffered();
      if (!f) break;
      handle_client(*f);
    }
    if (renderer_) {
      while (renderer_ && client_.open()) {
        const auto f = renderer_->control().buffered();
        if (!f) break;
        relay(*f);
      }
      for (std::size_t i = 0; i < images_.size(); ++i) {
        while (client_.open()) {
          const auto f = images_[i]->buffered();
          if (!f) break;
          relay(*f);
        }
      }
    }
  }

  void poll_once() {
    try {
      handle_buffered();
    } catch (const ProtocolFailure& e) {
      log_.line(std::string("protocol error: ") + e.what());
      client_.fail(e.code(), e.what());
      return;
    } catch (const ConnectionClosed&) {
      client_.close();
      return;
    }
    if (!client_.open()) return;
    std::vector<pollfd> fds{{client_.fd(), POLLIN, 0}};
    for (auto& t : tins_) fds.push_back({t->frames().fd(), POLLIN, 0});
    const std::size_t renderer_fds = fds.size();
    if (renderer_) {
      fds.push_back({renderer_->control().fd(), POLLIN, 0});
      fds.push_back({renderer_->listener_fd(), POLLIN, 0});
      fds.push_back({renderer_->output_fd(), POLLIN, 0});
      for (auto& c : images_) fds.push_back({c->fd(), POLLIN, 0});
    }
    const std::size_t tin_count = tins_.size();
    if (::poll(fds.data(), fds.size(), kPollMilliseconds) <= 0) return;
    try {
      if (fds[0].revents) from_client();
      for (std::size_t i = tin_count; i-- > 0;)
        if (fds[1 + i].revents) from_tin(i);
      const std::size_t r = renderer_fds;
      if (!renderer_ || !client_.open()) return;
      if (fds.size() <= r) return;  // the renderer started while the client's frames were handled
      if (fds[r].revents) from_renderer(renderer_->control());
      if (fds[r + 1].revents & POLLIN) {
        if (auto c = renderer_->accept_images()) images_.push_back(std::move(c));
      }
      if (fds[r + 2].revents) renderer_->read_output();
      for (std::size_t i = 0; i < images_.size() && renderer_; ++i) {
        if (fds.size() > r + 3 + i && fds[r + 3 + i].revents) from_renderer(*images_[i]);
      }
    } catch (const ConnectionClosed&) {
      // The client went away (a write failed): end the session.
      log_.line("the client went away");
      client_.close();
    }
  }

  void from_client() {
    try {
      if (!client_.read_available()) {
        log_.line("the client closed the connection");
        client_.close();
        return;
      }
      while (client_.open()) {
        const auto f = client_.buffered();
        if (!f) break;
        handle_client(*f);
      }
    } catch (const ProtocolFailure& e) {
      log_.line(std::string("protocol error from the client: ") + e.what());
      client_.fail(e.code(), e.what());
    }
  }

  void handle_client(const Frame& f) {
    try {
      switch (f.type) {
        case MessageType::Open: {
          const OpenMessage m = decode_open(f);
          if (!m.dataset.empty()) apply_and_log({{"-dataset", m.dataset}});
          open_ranks_ = int(m.ranks);
          opened_ = true;
          reply_text(MessageType::Status, f.request_id, status().dump());
          return;
        }
        case MessageType::Set: {
          const OptionList options = decode_set(f);
          apply_and_log(options);
          if (renderer_) renderer_->control().send(f);
          reply_text(MessageType::Status, f.request_id, "ok");
          return;
        }
        case MessageType::Render: render(f); return;
        case MessageType::Tin: {
          // Run where the DEM lives, in a child: the session keeps relaying meanwhile.
          const TinJob request = parse_tin_request(decode_set(f));
          tins_.push_back(std::make_unique<TinProcess>(request, f.request_id, config_.payload_limit));
          log_.line("tin " + request.dem + " (request " + std::to_string(f.request_id) + ")");
          return;
        }
        case MessageType::Status: reply_text(MessageType::Status, f.request_id, status().dump()); return;
        case MessageType::Perf:
          if (!renderer_) throw InputError("no renderer is running: render first");
          renderer_->control().send(f);
          return;
        case MessageType::Close:
          stop_renderer();
          opened_ = false;
          reply_text(MessageType::Status, f.request_id, status().dump());
          return;
        case MessageType::Bye:
          client_.send(make_frame(MessageType::Bye, f.request_id, {}, true));
          client_.close();
          return;
        default: throw InputError("pvrd does not take " + to_string(f.type) + " messages from a client now");
      }
    } catch (const InputError& e) {
      reply_error(f.request_id, e.what());
    } catch (const ProtocolFailure& e) {
      // A malformed payload: say so and end the connection, as for a bad frame.
      log_.line(std::string("protocol error from the client: ") + e.what());
      client_.fail(e.code(), e.what(), f.request_id);
    } catch (const ConnectionClosed&) {
      throw;
    } catch (const Error& e) {
      reply_error(f.request_id, e.what());
    }
  }

  // A TIN child's frames go to the client as they are (they carry the request's id);
  // its end without a final STATUS or ERROR is a failure the client is told of.
  void from_tin(std::size_t index) {
    TinProcess& t = *tins_[index];
    bool open = true, answered = false;
    try {
      open = t.frames().read_available();
      while (auto f = t.frames().buffered()) {
        if (f->type == MessageType::Status || f->type == MessageType::Error) answered = true;
        client_.send(*f);
      }
    } catch (const ProtocolFailure& e) {
      log_.line(std::string("protocol error from a TIN job: ") + e.what());
      open = false;
    }
    if (answered) {
      t.wait_exit();
    } else if (!open) {
      t.wait_exit();
      reply_error(t.request_id(), "the TIN job ended without a result (" + t.exit_description() + ")");
      log_.line("a TIN job died: " + t.exit_description());
    } else {
      return;
    }
    tins_.erase(tins_.begin() + std::ptrdiff_t(index));
  }

  void apply_and_log(const OptionList& options) {
    apply_session_options(settings_, options);  // all or nothing; throws InputError
    log_options_.insert(log_options_.end(), options.begin(), options.end());
  }

  void render(const Frame& f) {
    const RenderMessage m = decode_render(f);
    if (!opened_) throw InputError("no renderer session: OPEN first");
    check_ready_to_render(settings_);
    const int ranks = renderer_ranks(settings_, open_ranks_ > 0 ? open_ranks_ : config_.np);
    if (ranks > 1)
      (void)make_layout(settings_.pipeline.clusters, ranks,
                        settings_.pipeline.compositing);  // a clear error now, not a dead job later
    // A camera path's frames: as many as the file (where the renderer runs, here too) gives.
    std::uint32_t frames = m.frames;
    if (frames == 0) {
      const CameraPath path = read_camera_path(m.path);
      frames = std::uint32_t(path.frames > 0 ? path.frames : int(path.keys.size()));
    }
    if (renderer_ && renderer_->ranks() != ranks) stop_renderer();
    if (!renderer_) start_renderer(ranks);
    renderer_->control().send(f);
    // Frames kept where the renderer runs (-keep) or dropped (-discard) do not come: the STATUS is the reply.
    const bool frames_come = settings_.keep_dir.empty() && !settings_.pipeline.discard;
    pending_[f.request_id].frames = frames_come ? frames : 0;
  }

  void start_renderer(int ranks) {
    renderer_ = std::make_unique<RendererProcess>(config_, ranks, log_.who());
    if (!log_options_.empty()) renderer_->control().send(make_frame(MessageType::Set, 0, encode_set(log_options_)));
  }

  void stop_renderer() {
    if (!renderer_) return;
    renderer_.reset();  // CLOSE, grace, then the process group
    images_.clear();
    fail_pending("the renderer was stopped");
  }

  void fail_pending(const std::string& why) {
    for (auto& [id, p] : pending_) reply_error(id, why);
    pending_.clear();
  }

  void renderer_died() {
    const std::string why = "the renderer exited (" + renderer_->exit_description() + ")";
    log_.line(why);
    renderer_.reset();
    images_.clear();
    fail_pending(why);
  }

  void from_renderer(Connection& c) {
    bool open = true;
    try {
      open = c.read_available();
      while (auto f = c.buffered()) relay(*f);
    } catch (const ProtocolFailure& e) {
      log_.line(std::string("protocol error from the renderer: ") + e.what());
      open = false;
    }
    if (!open && renderer_ && &c == &renderer_->control()) {
      // The master's connection ended: the job is over or dying; let waitpid tell.
      for (int i = 0; i < kRendererExitPolls && !renderer_->exited(); ++i)
        ::poll(nullptr, 0, kRendererExitPollMilliseconds);
      if (renderer_->exited()) renderer_died();
      else stop_renderer();
    } else if (!open) {
      std::erase_if(images_, [&](const auto& p) { return p.get() == &c; });
    }
  }

  void relay(const Frame& f) {
    auto it = pending_.find(f.request_id);
    if (f.type == MessageType::Image) {
      client_.send(f);
      ++frames_relayed_;
      if (it != pending_.end()) {
        ++it->second.relayed;
        flush_if_complete(it);
      }
      return;
    }
    if (it != pending_.end() && f.type == MessageType::Status) {
      it->second.reply = f;
      flush_if_complete(it);
      return;
    }
    if (it != pending_.end()) pending_.erase(it);  // an ERROR ends the render
    client_.send(f);
  }

  void flush_if_complete(std::map<std::uint32_t, PendingRender>::iterator it) {
    if (!it->second.reply || it->second.relayed < it->second.frames) return;
    client_.send(*it->second.reply);
    pending_.erase(it);
  }

  nlohmann::json status() const {
    nlohmann::json options = nlohmann::json::array();
    for (const auto& [k, v] : log_options_) options.push_back({k, v});
    return {{"session", number_},
            {"open", opened_},
            {"renderer", renderer_ ? "running" : "stopped"},
            {"renderer_ranks", renderer_ ? renderer_->ranks() : 0},
            {"ranks", renderer_ranks(settings_, open_ranks_ > 0 ? open_ranks_ : config_.np)},
            {"dataset", settings_.job.dataset},
            {"image", {settings_.job.width, settings_.job.height}},
            {"renders_pending", pending_.size()},
            {"tins_running", tins_.size()},
            {"frames_relayed", frames_relayed_},
            {"options", options}};
  }

  Connection client_;
  DaemonConfig config_;
  std::string token_;
  SessionLog log_;
  int number_;
  SessionSettings settings_;
  OptionList log_options_;  // every accepted SET pair, replayed to a new renderer
  bool opened_ = false;
  int open_ranks_ = 0;
  std::unique_ptr<RendererProcess> renderer_;
  std::vector<std::unique_ptr<Connection>> images_;
  std::map<std::uint32_t, PendingRender> pending_;
  std::vector<std::unique_ptr<TinProcess>> tins_;  // TIN requests running
  std::uint64_t frames_relayed_ = 0;
};

}  // namespace

void serve_client(Socket client, const DaemonConfig& config, const std::string& token, int session_number) {
  try {
    ClientSession(std::move(client), config, token, session_number).run();
  } catch (const std::exception& e) {
    SessionLog("pvrd: session " + std::to_string(session_number)).line(std::string("ended: ") + e.what());
  }
}

}  // namespace pvr
