#include <gtest/gtest.h>

#include "rover_turn_assist/scip/line_framer.h"

namespace rover_turn_assist::scip
{
namespace
{
std::vector<std::string> drain(LineFramer& f)
{
  std::vector<std::string> out;
  std::string l;
  while (f.pop(l))
    out.push_back(l);
  return out;
}
}  // namespace

TEST(LineFramer, AcceptsLfCrAndCrLf)
{
  LineFramer f;
  f.feed("QT\n00P\n\nBM\r00P\r\rVV\r\n00P\r\n\r\n");
  EXPECT_EQ(drain(f), (std::vector<std::string>{"QT", "00P", "", "BM", "00P", "", "VV", "00P", ""}));
}

TEST(LineFramer, CarriesPartialLinesAcrossFeeds)
{
  LineFramer f;
  f.feed("GD00");
  EXPECT_FALSE(f.hasLine());
  f.feed("44\r");
  f.feed("\n00P");  // the LF of a CR LF split across reads is not an empty line
  EXPECT_EQ(drain(f), (std::vector<std::string>{"GD0044"}));
  f.feed("\n");
  EXPECT_EQ(drain(f), (std::vector<std::string>{"00P"}));
}

TEST(LineFramer, DropsOverlongLinesWhole)
{
  LineFramer f(8);
  f.feed("0123456789abcdef\nok\n");
  EXPECT_EQ(drain(f), (std::vector<std::string>{"ok"}));
  EXPECT_EQ(f.overflows(), 1u);
}

TEST(LineFramer, PushFrontAndClear)
{
  LineFramer f;
  f.feed("a\nb\npart");
  std::string l;
  ASSERT_TRUE(f.pop(l));
  f.pushFront("again");
  EXPECT_EQ(drain(f), (std::vector<std::string>{"again", "b"}));
  f.clear();
  f.feed("\n");
  EXPECT_EQ(drain(f), (std::vector<std::string>{""}));  // the partial "part" was forgotten
}
}  // namespace rover_turn_assist::scip

namespace rover_turn_assist::scip
{
TEST(LineFramer, KeepsOrderWhileItsRingGrows)
{
  LineFramer f;
  std::vector<std::string> expected;
  for (int i = 0; i < 20; ++i)
  {
    f.feed(std::to_string(i) + "\n");
    expected.push_back(std::to_string(i));
  }
  std::string l;
  for (int i = 0; i < 3; ++i)
    ASSERT_TRUE(f.pop(l));
  expected.erase(expected.begin(), expected.begin() + 3);
  f.pushFront("b");
  f.pushFront("a");
  expected.insert(expected.begin(), {"a", "b"});
  for (int i = 20; i < 40; ++i)
  {
    f.feed(std::to_string(i) + "\r\n");
    expected.push_back(std::to_string(i));
  }
  EXPECT_EQ(drain(f), expected);
  for (int i = 0; i < 8; ++i)
    f.feed("x\n");
  for (int i = 0; i < 4; ++i)
    f.pushFront("y");  // pushFront into a full ring
  EXPECT_EQ(drain(f), (std::vector<std::string>{"y", "y", "y", "y", "x", "x", "x", "x", "x", "x", "x", "x"}));
}
}  // namespace rover_turn_assist::scip
