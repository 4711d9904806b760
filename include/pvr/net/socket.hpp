#pragma once
// TCP endpoints and frame-level connections (POSIX sockets). Writes never
// raise SIGPIPE; a peer that goes away is a ConnectionClosed exception.
#include <optional>
#include <string>

#include "pvr/core/error.hpp"
#include "pvr/net/frame.hpp"

namespace pvr {

struct Endpoint {
  std::string host = "127.0.0.1";
  int port = 0;
  std::string text() const { return host + ":" + std::to_string(port); }
};
// "HOST:PORT" (PORT 0..65535; 0 means any free port when listening). Throws InputError.
Endpoint parse_endpoint(const std::string& text);

class ConnectionClosed : public Error {
 public:
  using Error::Error;
};

// An owned file descriptor.
class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  Socket(Socket&& o) noexcept : fd_(o.release()) {}
  Socket& operator=(Socket&& o) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  ~Socket() { reset(); }
  int fd() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release();
  void reset();

 private:
  int fd_ = -1;
};

Socket listen_tcp(const Endpoint& where, int backlog = 64);  // throws Error naming the address
int local_port(const Socket& s);
Socket connect_tcp(const Endpoint& where);  // throws Error naming the address
// The next connection on a listening socket (invalid when none is pending).
// Both ends of every connection have Nagle off: a small frame after a large one
// (a render's STATUS after its last IMAGE) must not wait for a delayed ACK.
Socket accept_tcp(const Socket& listener);
// Waits up to timeout_ms (negative: forever) for the fd to be readable.
bool wait_readable(int fd, int timeout_ms);

// Frames over a connected socket.
class Connection {
 public:
  explicit Connection(Socket socket, std::uint64_t payload_limit = kDefaultPayloadLimit)
      : socket_(std::move(socket)), decoder_(payload_limit) {}
  int fd() const { return socket_.fd(); }
  bool open() const { return socket_.valid(); }

  void send(const Frame& frame);  // blocking, whole frame; ConnectionClosed if the peer is gone
  // Reads what the socket has (one read) into the decoder. False at end of
  // stream. Throws ProtocolFailure when the bytes break the protocol.
  bool read_available();
  // A frame already buffered, if any (call after read_available()).
  std::optional<Frame> buffered();
  // Blocks up to timeout_ms for one whole frame; nullopt on timeout. Throws
  // ConnectionClosed at end of stream, ProtocolFailure on a bad frame.
  std::optional<Frame> receive(int timeout_ms);
  // Tells the peer why (an ERROR frame), then closes. Never throws.
  void fail(ProtocolError code, const std::string& message, std::uint32_t request_id = 0);
  void close() { socket_.reset(); }

 private:
  void throw_if_failed();
  Socket socket_;
  FrameDecoder decoder_;
};

}  // namespace pvr
