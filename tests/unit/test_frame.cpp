// The wire protocol's framing (docs/protocol.md): round trips, incremental
// arrival, and every malformed frame rejected before anything is allocated.
#include <gtest/gtest.h>

#include <random>

#include "pvr/net/frame.hpp"

namespace pvr {
namespace {

Frame sample(MessageType type, std::size_t size, std::uint32_t id) {
  Frame f;
  f.type = type;
  f.request_id = id;
  f.flags = kFlagReply;
  for (std::size_t i = 0; i < size; ++i) f.payload.push_back(std::uint8_t(i * 7 + id));
  return f;
}

TEST(Frame, RoundTripsByteByByteAndInBulk) {
  std::vector<std::uint8_t> stream;
  std::vector<Frame> sent;
  for (std::uint32_t i = 0; i < 11; ++i) {
    sent.push_back(sample(MessageType(i + 1), i * 37, i));
    const auto bytes = encode_frame(sent.back());
    ASSERT_EQ(bytes.size(), kHeaderSize + sent.back().payload.size());
    stream.insert(stream.end(), bytes.begin(), bytes.end());
  }
  for (std::size_t chunk : {std::size_t(1), std::size_t(5), stream.size()}) {
    FrameDecoder d;
    std::vector<Frame> got;
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
      d.feed(stream.data() + i, std::min(chunk, stream.size() - i));
      while (auto f = d.next()) got.push_back(*f);
    }
    d.finish();
    EXPECT_FALSE(d.failed()) << d.error_message();
    ASSERT_EQ(got.size(), sent.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].type, sent[i].type);
      EXPECT_EQ(got[i].request_id, sent[i].request_id);
      EXPECT_EQ(got[i].flags, sent[i].flags);
      EXPECT_EQ(got[i].payload, sent[i].payload);
    }
  }
}

void expect_rejected(std::vector<std::uint8_t> bytes, ProtocolError error, const std::string& fragment) {
  FrameDecoder d(1024);
  d.feed(bytes.data(), bytes.size());
  EXPECT_FALSE(d.next().has_value());
  d.finish();
  ASSERT_TRUE(d.failed());
  EXPECT_EQ(d.error(), error);
  EXPECT_NE(d.error_message().find(fragment), std::string::npos) << d.error_message();
}

TEST(Frame, RejectsEveryMalformedHeader) {
  const auto good = encode_frame(sample(MessageType::Status, 10, 1));
  auto magic = good;
  magic[0] = 'X';
  expect_rejected(magic, ProtocolError::BadMagic, "bad magic");
  expect_rejected({'G', 'E', 'T'}, ProtocolError::BadMagic, "bad magic");  // caught before a full header
  auto version = good;
  version[4] = 2;
  expect_rejected(version, ProtocolError::VersionMismatch, "version 2");
  auto type = good;
  type[6] = 99;
  expect_rejected(type, ProtocolError::UnknownType, "unknown message type 99");
  auto huge = good;
  huge.resize(kHeaderSize);  // no payload yet: the length alone condemns it
  huge[16 + 4] = 1;          // 2^32 bytes
  expect_rejected(huge, ProtocolError::TooLong, "over the limit");
  auto truncated = good;
  truncated.pop_back();
  expect_rejected(truncated, ProtocolError::Truncated, "ended inside a frame");
}

TEST(Frame, NothingIsAcceptedAfterAnError) {
  FrameDecoder d;
  const std::uint8_t junk[] = {'x', 'y', 'z'};
  d.feed(junk, 3);
  const auto good = encode_frame(sample(MessageType::Bye, 0, 0));
  d.feed(good.data(), good.size());
  EXPECT_FALSE(d.next().has_value());
  EXPECT_TRUE(d.failed());
}

TEST(Frame, RandomAndMutatedInputNeverCrashes) {
  std::mt19937 rng(42);
  const auto good = encode_frame(sample(MessageType::Image, 64, 9));
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<std::uint8_t> bytes = good;
    const int mutations = 1 + int(rng() % 4);
    for (int m = 0; m < mutations; ++m) bytes[rng() % bytes.size()] = std::uint8_t(rng());
    if (rng() % 3 == 0) bytes.resize(rng() % (bytes.size() + 1));
    FrameDecoder d(4096);
    d.feed(bytes.data(), bytes.size());
    while (auto f = d.next()) ASSERT_LE(f->payload.size(), 4096u);
    d.finish();
  }
}

}  // namespace
}  // namespace pvr
