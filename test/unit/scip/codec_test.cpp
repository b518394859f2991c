#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "fake_streams.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/scip/codec.h"

namespace rover_turn_assist::scip::test
{
std::string readCapture()
{
  const std::string path = std::string(RTA_SOURCE_DIR) + "/test/data/urg04lx/urg04lx_gd_capture_A.bin";
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw DataError("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace rover_turn_assist::scip::test

namespace rover_turn_assist::scip
{
namespace
{
std::vector<std::string> splitLines(const std::string& bytes)
{
  std::vector<std::string> lines;
  std::string cur;
  for (const char c : bytes)
  {
    if (c == '\n')
    {
      lines.push_back(cur);
      cur.clear();
    }
    else
      cur.push_back(c);
  }
  EXPECT_TRUE(cur.empty()) << "bytes after the last LF";
  return lines;
}
}  // namespace

TEST(ScipCodec, ChecksumSpecVectors)
{
  EXPECT_EQ(checksum("Hokuyo"), 'o');
  const std::map<std::string, char> status = {{"00", 'P'}, {"99", 'b'}, {"01", 'Q'}, {"02", 'R'}, {"03", 'S'},
                                              {"04", 'T'}, {"10", 'Q'}, {"0A", 'a'}, {"0E", 'e'}, {"0I", 'i'},
                                              {"05", 'U'}, {"06", 'V'}, {"07", 'W'}, {"0L", 'l'}};
  for (const auto& [st, sum] : status)
    EXPECT_EQ(checksum(st), sum) << st;
  EXPECT_TRUE(hasValidChecksum("00P"));
  EXPECT_FALSE(hasValidChecksum("00Q"));
  EXPECT_FALSE(hasValidChecksum("P"));
  EXPECT_FALSE(hasValidChecksum(""));
}

TEST(ScipCodec, ParameterSumExcludesTheSemicolon)
{
  EXPECT_TRUE(hasValidParameterChecksum("DMIN:20;4", false));
  EXPECT_FALSE(hasValidParameterChecksum("DMIN:20;o", false));
  EXPECT_TRUE(hasValidParameterChecksum("DMIN:20;o", true));  // the other models' variant
  EXPECT_TRUE(hasValidParameterChecksum("VEND:Hokuyo Automatic Co.,Ltd.;[", false));
  EXPECT_TRUE(hasValidParameterChecksum("SERI:H1620274;K", false));
  EXPECT_FALSE(hasValidParameterChecksum("DMIN:204", true));
}

TEST(ScipCodec, ValueEncodingSpecVectors)
{
  EXPECT_EQ(decodeValue("CB"), 1234u);
  EXPECT_EQ(decodeValue("1Dh"), 5432u);
  EXPECT_EQ(decodeValue("m2@0"), 16000000u);
  EXPECT_EQ(encodeValue(1234, 2), "CB");
  EXPECT_EQ(encodeValue(5432, 3), "1Dh");
  EXPECT_EQ(encodeValue(16000000, 4), "m2@0");
  EXPECT_EQ(decodeValue("ZR3h"), 11149560u);
}

TEST(ScipCodec, RejectsBadCharactersAndOverflow)
{
  EXPECT_THROW(decodeValue("C\x7f"), DataError);
  EXPECT_THROW(decodeValue("/0"), DataError);
  EXPECT_THROW(decodeValue(""), DataError);
  EXPECT_THROW(decodeValue("00000"), DataError);
  EXPECT_THROW(encodeValue(4096, 2), DataError);
  EXPECT_THROW(encodeValue(1u << 24, 4), DataError);
  std::vector<std::uint32_t> v;
  EXPECT_THROW(decodeValues("0000", 3, v), DataError);
  EXPECT_THROW(decodeValues("00p", 3, v), DataError);
}

TEST(ScipCodec, EncodeDecodeRoundTripAllWidths)
{
  for (int chars = 1; chars <= 4; ++chars)
  {
    const std::uint32_t max = (1u << (6 * chars)) - 1;
    for (std::uint32_t v : {0u, 1u, 19u, 20u, max / 3, max})
      EXPECT_EQ(decodeValue(encodeValue(v, chars)), v) << chars << " " << v;
  }
}

TEST(ScipCodec, DataBlocksAreCutEvery64Characters)
{
  std::string data;
  for (int i = 0; i < 682; ++i)
    appendEncoded(data, static_cast<std::uint32_t>(i * 7), 3);
  std::string out;
  appendDataBlocks(out, data);
  const auto lines = splitLines(out);
  ASSERT_EQ(lines.size(), 32u);
  for (std::size_t i = 0; i + 1 < lines.size(); ++i)
    EXPECT_EQ(lines[i].size(), 65u);
  EXPECT_EQ(lines.back().size(), 63u);
  std::string joined;
  for (const auto& l : lines)
  {
    EXPECT_TRUE(hasValidChecksum(l));
    joined.append(l, 0, l.size() - 1);
  }
  EXPECT_EQ(joined, data);
}

// The real capture: test/data/urg04lx/README.md's statistics.
TEST(ScipCodec, RealCaptureDecodesToTheDocumentedStatistics)
{
  const std::string bytes = test::readCapture();
  ASSERT_EQ(bytes.size(), 2134u);
  const auto lines = splitLines(bytes);
  ASSERT_EQ(lines.size(), 36u);
  EXPECT_EQ(lines[0], "GD0044072501");
  EXPECT_EQ(lines[1], "00P");
  EXPECT_TRUE(lines[35].empty());
  int sums = 0;
  for (std::size_t i = 1; i < 35; ++i)
    sums += hasValidChecksum(lines[i]) ? 1 : 0;
  EXPECT_EQ(sums, 34);
  EXPECT_EQ(decodeValue(std::string_view(lines[2]).substr(0, 4)), 11149560u);
  std::string data;
  int breaks_inside_value = 0;
  for (std::size_t i = 3; i < 35; ++i)
  {
    data.append(lines[i], 0, lines[i].size() - 1);
    if (i < 34 && data.size() % 3 != 0)
      ++breaks_inside_value;
  }
  EXPECT_EQ(data.size(), 2046u);
  EXPECT_EQ(breaks_inside_value, 21);
  std::vector<std::uint32_t> v;
  decodeValues(data, 3, v);
  ASSERT_EQ(v.size(), 682u);
  std::map<std::uint32_t, int> codes;
  int valid = 0, above_4095 = 0;
  std::uint32_t min_valid = 1u << 30, max_valid = 0;
  for (const auto x : v)
  {
    if (x < 20)
      ++codes[x];
    else
    {
      ++valid;
      min_valid = std::min(min_valid, x);
      max_valid = std::max(max_valid, x);
      above_4095 += x > 4095 ? 1 : 0;
    }
  }
  EXPECT_EQ(valid, 597);
  EXPECT_EQ(codes, (std::map<std::uint32_t, int>{{0, 53}, {6, 24}, {7, 8}}));
  EXPECT_EQ(min_valid, 90u);
  EXPECT_EQ(max_valid, 5461u);
  EXPECT_EQ(v[654 - 44], 90u);
  EXPECT_EQ(v[684 - 44], 5461u);
  EXPECT_EQ(above_4095, 15);
  EXPECT_EQ(v[384 - 44], 293u);
  // 3505 mm rebuilt across the line-1/line-2 break ('0' | 'fa').
  EXPECT_EQ(lines[3].substr(60, 4), "0fa0");
  EXPECT_EQ(lines[4].substr(0, 3), "fa0");
  EXPECT_EQ(v[21], 3505u);
  const std::vector<std::uint32_t> first = {6, 6, 6, 4190, 6, 7, 6, 6, 7, 6, 6, 6};
  EXPECT_EQ(std::vector<std::uint32_t>(v.begin(), v.begin() + 12), first);
}
}  // namespace rover_turn_assist::scip
