// The wire protocol's framing (docs/protocol.md): round trips, incremental
// arrival, and every malformed frame rejected before anything is allocated.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pvr/net/frame.hpp"
#include "pvr/net/messages.hpp"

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

TinPartMessage tin_part() {
  TinPartMessage m;
  m.level = 1;
  m.epsilon = 2.5;
  m.description = "bijou.asc";
  m.x0 = 500000, m.y0 = 4400000, m.dx = 30, m.dy = 30;
  m.first_vertex = 10;
  m.vertices = {{0, 0, 1.5}, {3, 0, 2.5}, {3, 3, -0.5}};
  m.triangles = {{10, 11, 12}, {0, 11, 12}};
  return m;
}

void expect_malformed_tin_part(const std::vector<std::uint8_t>& payload, const std::string& says) {
  try {
    decode_tin_part(make_frame(MessageType::TinPart, 1, payload));
    ADD_FAILURE() << "accepted; expected: " << says;
  } catch (const ProtocolFailure& e) {
    EXPECT_EQ(e.code(), ProtocolError::MalformedPayload);
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

// TIN_PART (a TIN streamed back for :s tin): round trip, and every count
// checked against the bytes left before anything is allocated.
TEST(Frame, TinPartsRoundTripAndBadOnesAreRefused) {
  const TinPartMessage m = tin_part();
  const TinPartMessage back = decode_tin_part(make_frame(MessageType::TinPart, 1, encode_tin_part(m)));
  EXPECT_EQ(back.level, 1u);
  EXPECT_EQ(back.epsilon, 2.5);
  EXPECT_EQ(back.description, "bijou.asc");
  EXPECT_EQ(back.dy, 30);
  EXPECT_EQ(back.first_vertex, 10u);
  ASSERT_EQ(back.vertices.size(), 3u);
  EXPECT_EQ(back.vertices[2].height, -0.5);
  EXPECT_EQ(back.triangles, m.triangles);
  const std::vector<std::uint8_t> good = encode_tin_part(m);
  // Truncated: every shorter payload is refused, none read past its end.
  for (std::size_t n = 0; n < good.size(); ++n)
    expect_malformed_tin_part(std::vector<std::uint8_t>(good.begin(), good.begin() + std::ptrdiff_t(n)), "payload");
  std::vector<std::uint8_t> longer = good;
  longer.push_back(0);
  expect_malformed_tin_part(longer, "triangles need");
  // A vertex count that the payload cannot hold: refused before allocating.
  TinPartMessage lie = m;
  lie.vertices.clear();
  lie.triangles.clear();
  std::vector<std::uint8_t> bytes = encode_tin_part(lie);
  const std::size_t count_at = bytes.size() - 8;  // u32 vertices, u32 triangles
  for (int k = 0; k < 4; ++k) bytes[count_at + k] = 0xff;
  expect_malformed_tin_part(bytes, "vertices need");
  TinPartMessage outside = m;
  outside.triangles.push_back({0, 1, 13});
  expect_malformed_tin_part(encode_tin_part(outside), "uses vertex 13 of 13");
  TinPartMessage nan = m;
  nan.vertices[1].height = std::nan("");
  expect_malformed_tin_part(encode_tin_part(nan), "not a finite number");
  TinPartMessage negative = m;
  negative.vertices[0].column = -1;
  expect_malformed_tin_part(encode_tin_part(negative), "negative column");
  // The frame around it: a length over the limit is refused from the header alone.
  Frame big = sample(MessageType::TinPart, 64, 3);
  std::vector<std::uint8_t> header = encode_frame(big);
  header.resize(kHeaderSize);
  FrameDecoder d(32);
  d.feed(header.data(), header.size());
  EXPECT_FALSE(d.next().has_value());
  ASSERT_TRUE(d.failed());
  EXPECT_EQ(d.error(), ProtocolError::TooLong);
  EXPECT_EQ(to_string(MessageType::Tin), "TIN");
  EXPECT_EQ(to_string(MessageType::TinPart), "TIN_PART");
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
