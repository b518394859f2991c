#include <gtest/gtest.h>

#include "rover_turn_assist/base_protocol/frame.h"
#include "rover_turn_assist/common/errors.h"

using namespace rover_turn_assist::base_protocol;

namespace
{
std::string bytes(std::initializer_list<int> values)
{
  std::string s;
  for (int v : values)
    s.push_back(static_cast<char>(v));
  return s;
}
}  // namespace

TEST(Crc16CcittFalse, CatalogueVectors)
{
  EXPECT_EQ(crc16CcittFalse("123456789"), 0x29B1);
  EXPECT_EQ(crc16CcittFalse(""), 0xFFFF);
  EXPECT_EQ(crc16CcittFalse("A"), 0xB915);
}

TEST(Frame, HeartbeatMatchesTheProtocolDocumentExample)
{
  EXPECT_EQ(encodeFrame(0x02, 0, ""), bytes({0xAA, 0x55, 0x00, 0x02, 0x00, 0xAA, 0xFE}));
}

TEST(Frame, OversizedPayloadIsRefused)
{
  EXPECT_THROW(encodeFrame(0x01, 0, std::string(MAX_PAYLOAD + 1, 'x')), rover_turn_assist::DataError);
  EXPECT_NO_THROW(encodeFrame(0x01, 0, std::string(MAX_PAYLOAD, 'x')));
}

TEST(FrameParser, ReassemblesAFrameFedByteByByte)
{
  const std::string wire = encodeFrame(0x90, 7, "hello");
  FrameParser p;
  for (std::size_t i = 0; i + 1 < wire.size(); ++i)
  {
    p.feed(wire.substr(i, 1));
    EXPECT_FALSE(p.next().has_value()) << "after byte " << i;
  }
  p.feed(wire.substr(wire.size() - 1));
  const auto r = p.next();
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->valid);
  EXPECT_EQ(r->frame.id, 0x90);
  EXPECT_EQ(r->frame.seq, 7);
  EXPECT_EQ(r->frame.payload, "hello");
  EXPECT_EQ(p.buffered(), 0u);
}

TEST(FrameParser, SkipsAndCountsGarbageIncludingLoneSyncBytes)
{
  FrameParser p;
  p.feed(bytes({0x00, 0xAA, 0x13, 0xAA}) + encodeFrame(0x80, 1, "ab"));
  const auto r = p.next();
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->valid);
  EXPECT_EQ(r->frame.payload, "ab");
  EXPECT_EQ(p.garbageBytes(), 4u);
}

TEST(FrameParser, CrcErrorIsReportedAndTheNextFrameStillDecodes)
{
  std::string bad = encodeFrame(0x03, 5, "abcd");
  bad[6] ^= 0x01;
  FrameParser p;
  p.feed(bad + encodeFrame(0x05, 6, ""));
  auto r = p.next();
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->valid);
  EXPECT_EQ(r->fault, FrameFault::BAD_CRC);
  EXPECT_EQ(r->frame.id, 0x03);
  EXPECT_EQ(r->frame.seq, 5);
  r = p.next();
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->valid);
  EXPECT_EQ(r->frame.id, 0x05);
  EXPECT_FALSE(p.next().has_value());
}

TEST(FrameParser, FrameHiddenInsideATruncatedOneIsRecovered)
{
  // A header whose body was cut off by a real frame: the CRC fails, the parser resynchronises
  // inside the rejected bytes and finds the real frame.
  const std::string real = encodeFrame(0x90, 9, "xyz");
  FrameParser p;
  p.feed(bytes({0xAA, 0x55, 0x04, 0x03, 0x01}) + real + std::string(4, '\0'));
  bool found = false;
  while (auto r = p.next())
    if (r->valid && r->frame.id == 0x90 && r->frame.payload == "xyz")
      found = true;
  EXPECT_TRUE(found);
}

TEST(FrameParser, OverlongLengthIsABadLength)
{
  FrameParser p;
  p.feed(bytes({0xAA, 0x55, 0x41, 0x03, 0x09}));
  const auto r = p.next();
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->valid);
  EXPECT_EQ(r->fault, FrameFault::BAD_LENGTH);
  EXPECT_EQ(r->frame.id, 0x03);
  EXPECT_EQ(r->frame.seq, 0x09);
  EXPECT_FALSE(p.next().has_value());
}

TEST(FrameParser, ResetDropsAPartialFrame)
{
  const std::string wire = encodeFrame(0x90, 1, "abc");
  FrameParser p;
  p.feed(wire.substr(0, 4));
  p.reset();
  p.feed(wire);
  const auto r = p.next();
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->valid);
}
