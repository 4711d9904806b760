// pvrd against hostile and broken clients: every malformed frame gets an
// ERROR and a closed connection, and pvrd goes on serving.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>
#include "pvr/net/messages.hpp"
#include "pvr/net/socket.hpp"
#include "pvr/tin/tin_job.hpp"
#include "test_support.hpp"

namespace pvr {
namespace {

class Pvrd : public ::testing::Test {
 protected:
  void SetUp() override {
    token_path_ = dir_.path() + "/token";
    { std::ofstream(token_path_) << "the-secret\n"; }
    ::chmod(token_path_.c_str(), 0600);
    const std::string command = std::string(PVRD_EXECUTABLE) + " --listen 127.0.0.1:0 --token-file " + token_path_ +
                                " --handshake-timeout 1000 --max-sessions 3 2>" + dir_.path() + "/pvrd.log";
    pipe_ = ::popen(("exec " + command).c_str(), "r");
    ASSERT_NE(pipe_, nullptr);
    char line[256] = {0};
    ASSERT_NE(std::fgets(line, sizeof line, pipe_), nullptr);
    const std::string text = line;
    port_ = std::stoi(text.substr(text.rfind(':') + 1));
  }
  void TearDown() override {
    // popen's shell exec'd pvrd: SIGTERM it through its process, found by port owner = child of popen.
    std::system(("pkill -TERM -f 'token-file " + token_path_ + "'").c_str());
    ::pclose(pipe_);
  }

  Connection connect() { return Connection(connect_tcp({"127.0.0.1", port_})); }

  // Sends raw bytes, returns the ERROR code pvrd answered with, and checks the connection then closed.
  std::uint32_t error_for(const std::vector<std::uint8_t>& bytes, bool after_handshake = false) {
    Connection c = connect();
    if (after_handshake) handshake(c, "the-secret");
    const auto n = ::send(c.fd(), bytes.data(), bytes.size(), MSG_NOSIGNAL);
    EXPECT_EQ(std::size_t(n), bytes.size());
    if (!bytes.empty() && bytes.size() < kHeaderSize + 8) ::shutdown(c.fd(), SHUT_WR);  // a truncated frame ends here
    const auto f = c.receive(5000);
    EXPECT_TRUE(f.has_value());
    if (!f) return 0;
    EXPECT_EQ(f->type, MessageType::Error);
    const ErrorMessage e = decode_error(*f);
    EXPECT_THROW(c.receive(5000), ConnectionClosed) << "pvrd should close after: " << e.message;
    return std::uint32_t(e.code);
  }

  static std::optional<Frame> handshake(Connection& c, const std::string& token) {
    c.send(make_frame(MessageType::Hello, 1, encode_hello({1, 1, "test"})));
    const auto hello = c.receive(5000);
    EXPECT_TRUE(hello && hello->type == MessageType::Hello);
    c.send(make_frame(MessageType::Auth, 2, encode_text(token)));
    return c.receive(5000);
  }

  void expect_serving() {
    Connection c = connect();
    const auto reply = handshake(c, "the-secret");
    ASSERT_TRUE(reply.has_value());
    EXPECT_EQ(reply->type, MessageType::Status);
    c.send(make_frame(MessageType::Status, 3, encode_text("")));
    const auto status = c.receive(5000);
    ASSERT_TRUE(status.has_value());
    EXPECT_NE(decode_text(*status).find("\"open\":false"), std::string::npos);
  }

  static std::vector<std::uint8_t> hello_bytes() {
    return encode_frame(make_frame(MessageType::Hello, 1, encode_hello({1, 1, "test"})));
  }

  test::TempDir dir_;
  std::string token_path_;
  FILE* pipe_ = nullptr;
  int port_ = 0;
};

TEST_F(Pvrd, ServesAnAuthenticatedClient) { expect_serving(); }

TEST_F(Pvrd, RefusesAWrongToken) {
  Connection c = connect();
  const auto reply = handshake(c, "not-the-secret");
  ASSERT_TRUE(reply.has_value());
  ASSERT_EQ(reply->type, MessageType::Error);
  EXPECT_EQ(decode_error(*reply).code, ProtocolError::AuthenticationFailed);
  EXPECT_THROW(c.receive(5000), ConnectionClosed);
  expect_serving();
}

TEST_F(Pvrd, BadMagic) {
  std::vector<std::uint8_t> b = hello_bytes();
  b[0] = 'X';
  EXPECT_EQ(error_for(b), std::uint32_t(ProtocolError::BadMagic));
  EXPECT_EQ(error_for({'G', 'E', 'T', ' ', '/', ' ', 'H', 'T', 'T', 'P'}), std::uint32_t(ProtocolError::BadMagic));
  expect_serving();
}

TEST_F(Pvrd, WrongVersion) {
  std::vector<std::uint8_t> b = hello_bytes();
  b[4] = 2;
  EXPECT_EQ(error_for(b), std::uint32_t(ProtocolError::VersionMismatch));
  // A HELLO whose range leaves out version 1 is refused as a mismatch too.
  EXPECT_EQ(error_for(encode_frame(make_frame(MessageType::Hello, 1, encode_hello({2, 3, "future"})))),
            std::uint32_t(ProtocolError::VersionMismatch));
  expect_serving();
}

TEST_F(Pvrd, UnknownType) {
  std::vector<std::uint8_t> b = hello_bytes();
  b[6] = 99;
  EXPECT_EQ(error_for(b), std::uint32_t(ProtocolError::UnknownType));
  expect_serving();
}

TEST_F(Pvrd, HugeLengthIsRefusedBeforeAllocation) {
  std::vector<std::uint8_t> b = hello_bytes();
  for (int i = 16; i < 24; ++i) b[std::size_t(i)] = 0xff;  // 2^64 - 1 bytes
  EXPECT_EQ(error_for(b), std::uint32_t(ProtocolError::TooLong));
  std::vector<std::uint8_t> after = encode_frame(make_frame(MessageType::Set, 5, {}));
  after[16 + 4] = 0x40;  // 2^38 bytes, after the handshake
  EXPECT_EQ(error_for(after, true), std::uint32_t(ProtocolError::TooLong));
  expect_serving();
}

TEST_F(Pvrd, TruncatedPayload) {
  std::vector<std::uint8_t> b = hello_bytes();
  b.resize(kHeaderSize + 3);  // the header promises more than arrives
  EXPECT_EQ(error_for(b), std::uint32_t(ProtocolError::Truncated));
  EXPECT_EQ(error_for({'P', 'V', 'R', '1', 1}), std::uint32_t(ProtocolError::Truncated));  // inside the header
  expect_serving();
}

TEST_F(Pvrd, MalformedPayloads) {
  // A HELLO whose string runs past its payload.
  PayloadWriter w;
  w.u16(1).u16(1).u32(1000);
  EXPECT_EQ(error_for(encode_frame(make_frame(MessageType::Hello, 1, std::move(w.result())))),
            std::uint32_t(ProtocolError::MalformedPayload));
  // After the handshake: a SET claiming four billion pairs, a RENDER with NaN.
  PayloadWriter set;
  set.u32(0xffffffffu);
  EXPECT_EQ(error_for(encode_frame(make_frame(MessageType::Set, 5, std::move(set.result()))), true),
            std::uint32_t(ProtocolError::MalformedPayload));
  RenderMessage r;
  r.start_degrees = std::nan("");
  EXPECT_EQ(error_for(encode_frame(make_frame(MessageType::Render, 6, encode_render(r))), true),
            std::uint32_t(ProtocolError::MalformedPayload));
  expect_serving();
}

TEST_F(Pvrd, SilentClientsTimeOutAndFloodsAreLimited) {
  // Three connections that never speak fill --max-sessions 3; a fourth is refused
  // at once with a clear message; after the handshake timeout all three are dropped.
  std::vector<Connection> silent;
  for (int i = 0; i < 3; ++i) silent.push_back(connect());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  {
    Connection c = connect();
    const auto f = c.receive(5000);
    ASSERT_TRUE(f.has_value());
    EXPECT_NE(decode_error(*f).message.find("too many sessions"), std::string::npos);
  }
  for (Connection& s : silent) {
    const auto f = s.receive(5000);  // ERROR: no HELLO within the timeout
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->type, MessageType::Error);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(800));  // reaped within pvrd's poll period
  expect_serving();
}

TEST_F(Pvrd, RequestsInTheWrongOrderGetErrorsNotCrashes) {
  Connection c = connect();
  ASSERT_TRUE(handshake(c, "the-secret").has_value());
  c.send(make_frame(MessageType::Render, 7, encode_render({})));  // before OPEN
  auto f = c.receive(5000);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->type, MessageType::Error);
  EXPECT_EQ(decode_error(*f).message, "no renderer session: OPEN first");
  c.send(make_frame(MessageType::Perf, 8, encode_text("memory cluster")));
  f = c.receive(5000);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(decode_error(*f).message, "no renderer is running: render first");
  c.send(make_frame(MessageType::Image, 9, {}));
  f = c.receive(5000);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->type, MessageType::Error);
  c.send(make_frame(MessageType::Open, 10, encode_open({1, ""})));
  ASSERT_TRUE(c.receive(5000).has_value());
  c.send(make_frame(MessageType::Render, 11, encode_render({})));  // no dataset yet
  f = c.receive(5000);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(decode_error(*f).message, "no dataset: set -dataset first");
  c.send(make_frame(MessageType::Set, 12, encode_set({{"-imagesz", "0,0"}})));
  f = c.receive(5000);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(decode_error(*f).message, "-imagesz: expected X,Y with integers in 1..16384 but got \"0,0\"");
  c.send(make_frame(MessageType::Bye, 13, {}));
  f = c.receive(5000);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->type, MessageType::Bye);
  expect_serving();
}

// :s tin's wire side: a TIN request is run where the DEM lives and comes back
// as TIN_PART frames and a STATUS with the statistics: the same TIN as `pvr
// tin`; bad requests are refused, a malformed one ends the connection.
TEST_F(Pvrd, StreamsATinAndRefusesBadRequests) {
  const std::string dem = test::shared_data("terrain/landlab_west_bijou_escarpment_129x67.asc");
  Connection c = connect();
  ASSERT_TRUE(handshake(c, "the-secret").has_value());
  c.send(make_frame(MessageType::Tin, 20, encode_set({{"-dem", dem}, {"-epsilon", "1"}})));
  std::size_t triangles = 0, vertices = 0, parts = 0;
  std::optional<Frame> f;
  while ((f = c.receive(20000)) && f->type == MessageType::TinPart) {
    EXPECT_EQ(f->request_id, 20u);
    const TinPartMessage m = decode_tin_part(*f);
    EXPECT_EQ(m.first_vertex, vertices);
    EXPECT_EQ(m.description, dem);
    triangles += m.triangles.size();
    vertices += m.vertices.size();
    ++parts;
  }
  ASSERT_TRUE(f.has_value());
  ASSERT_EQ(f->type, MessageType::Status) << (f->type == MessageType::Error ? decode_error(*f).message : "");
  const auto status = nlohmann::json::parse(decode_text(*f));
  ASSERT_EQ(status["levels"].size(), 1u);
  EXPECT_EQ(status["levels"][0]["triangles"].get<std::size_t>(), triangles);
  EXPECT_TRUE(status["levels"][0]["check"]["covers_exactly_once"].get<bool>());
  EXPECT_GE(parts, 1u);
  // The same as pvr tin in this process.
  TinJob job;
  job.dem = dem;
  job.epsilons = {1};
  job.quiet = true;
  EXPECT_EQ(run_tin_job(job), triangles);
  // Refused requests: the session stays.
  const auto refused = [&](const OptionList& options, const std::string& says) {
    c.send(make_frame(MessageType::Tin, 21, encode_set(options)));
    const auto e = c.receive(20000);
    ASSERT_TRUE(e.has_value());
    ASSERT_EQ(e->type, MessageType::Error);
    EXPECT_EQ(std::uint32_t(decode_error(*e).code), std::uint32_t(ProtocolError::RequestFailed));
    EXPECT_NE(decode_error(*e).message.find(says), std::string::npos) << decode_error(*e).message;
  };
  refused({{"-dem", dem}, {"-epsilon", "1"}, {"-colour", "red"}}, "bad option \"-colour\": must be -check, -dem,");
  refused({{"-dem", dem}}, "one of -epsilon E or -hierarchy");
  refused({{"-epsilon", "1"}}, "tin needs -dem FILE");
  refused({{"-dem", dem}, {"-epsilon", "x"}}, "expected a non-negative number for -epsilon");
  refused({{"-dem", "/nonexistent.asc"}, {"-epsilon", "1"}}, "/nonexistent.asc");  // from the job's child
  refused({{"-dem", dem}, {"-epsilon", "1"}, {"-feasibility", "strong"}, {"-start", "insertion"}},
          "--start greedy-cuts");
  c.send(make_frame(MessageType::Status, 22, encode_text("")));
  const auto s = c.receive(5000);
  ASSERT_TRUE(s.has_value());
  EXPECT_NE(decode_text(*s).find("\"tins_running\":0"), std::string::npos) << decode_text(*s);
  // A TIN payload claiming four billion pairs: malformed, the connection ends.
  PayloadWriter lie;
  lie.u32(0xffffffffu);
  EXPECT_EQ(error_for(encode_frame(make_frame(MessageType::Tin, 23, std::move(lie.result()))), true),
            std::uint32_t(ProtocolError::MalformedPayload));
  expect_serving();
}

}  // namespace
}  // namespace pvr
