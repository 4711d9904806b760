#include "pvr/net/socket.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "pvr/core/number_parsing.hpp"
#include "pvr/net/messages.hpp"

namespace pvr {
namespace {

std::string errno_text() { return std::strerror(errno); }

sockaddr_in resolve(const Endpoint& where) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(where.host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || !found) throw Error(where.text() + ": cannot resolve host: " + gai_strerror(rc));
  sockaddr_in addr = *reinterpret_cast<const sockaddr_in*>(found->ai_addr);
  freeaddrinfo(found);
  addr.sin_port = htons(std::uint16_t(where.port));
  return addr;
}

}  // namespace

Endpoint parse_endpoint(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) throw InputError("expected HOST:PORT, found '" + text + "'");
  const auto port = parse_integer(text.substr(colon + 1));
  if (!port || *port < 0 || *port > 65535) {
    throw InputError("'" + text + "': the port must be an integer in 0..65535");
  }
  return {text.substr(0, colon), int(*port)};
}

Socket& Socket::operator=(Socket&& o) noexcept {
  if (this != &o) {
    reset();
    fd_ = o.release();
  }
  return *this;
}

int Socket::release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void Socket::reset() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Socket listen_tcp(const Endpoint& where, int backlog) {
  const sockaddr_in addr = resolve(where);
  Socket s(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (!s.valid()) throw Error("socket: " + errno_text());
  const int one = 1;
  setsockopt(s.fd(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(s.fd(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    throw Error("cannot listen on " + where.text() + ": " + errno_text());
  }
  if (::listen(s.fd(), backlog) != 0) throw Error("cannot listen on " + where.text() + ": " + errno_text());
  return s;
}

int local_port(const Socket& s) {
  sockaddr_in addr{};
  socklen_t len = sizeof addr;
  if (getsockname(s.fd(), reinterpret_cast<sockaddr*>(&addr), &len) != 0) throw Error("getsockname: " + errno_text());
  return ntohs(addr.sin_port);
}

Socket connect_tcp(const Endpoint& where) {
  const sockaddr_in addr = resolve(where);
  Socket s(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (!s.valid()) throw Error("socket: " + errno_text());
  int rc;
  do rc = ::connect(s.fd(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr);
  while (rc != 0 && errno == EINTR);
  if (rc != 0) throw Error("cannot connect to " + where.text() + ": " + errno_text());
  const int one = 1;  // images and replies should not wait for Nagle
  setsockopt(s.fd(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return s;
}

Socket accept_tcp(const Socket& listener) {
  Socket s(::accept4(listener.fd(), nullptr, nullptr, SOCK_CLOEXEC));
  if (!s.valid()) return s;
  const int one = 1;
  setsockopt(s.fd(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return s;
}

bool wait_readable(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  while (true) {
    const int rc = ::poll(&p, 1, timeout_ms);
    if (rc > 0) return true;
    if (rc == 0) return false;
    if (errno != EINTR) throw Error("poll: " + errno_text());
  }
}

void Connection::send(const Frame& frame) {
  if (!open()) throw ConnectionClosed("the connection is closed");
  const std::vector<std::uint8_t> bytes = encode_frame(frame);
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(socket_.fd(), bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw ConnectionClosed(std::string("the peer closed the connection: ") + errno_text());
    sent += std::size_t(n);
  }
}

void Connection::throw_if_failed() {
  if (decoder_.failed()) throw ProtocolFailure(decoder_.error(), decoder_.error_message());
}

bool Connection::read_available() {
  if (!open()) return false;
  std::uint8_t buffer[65536];
  ssize_t n;
  do n = ::recv(socket_.fd(), buffer, sizeof buffer, 0);
  while (n < 0 && errno == EINTR);
  if (n <= 0) {
    decoder_.finish();
    throw_if_failed();
    return false;
  }
  decoder_.feed(buffer, std::size_t(n));
  throw_if_failed();
  return true;
}

std::optional<Frame> Connection::buffered() {
  std::optional<Frame> f = decoder_.next();
  throw_if_failed();
  return f;
}

std::optional<Frame> Connection::receive(int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (true) {
    if (auto f = buffered()) return f;
    int wait = -1;
    if (timeout_ms >= 0) {
      wait = int(
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count());
      if (wait <= 0) return std::nullopt;
    }
    if (!wait_readable(socket_.fd(), wait)) return std::nullopt;
    if (!read_available()) throw ConnectionClosed("the peer closed the connection");
  }
}

void Connection::fail(ProtocolError code, const std::string& message, std::uint32_t request_id) {
  try {
    if (open()) send(make_frame(MessageType::Error, request_id, encode_error({code, message}), true));
  } catch (const Error&) {
    // The peer is gone already; closing is all that is left.
  }
  close();
}

}  // namespace pvr
