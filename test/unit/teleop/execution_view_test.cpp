#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/teleop/execution_view.h"

namespace mv = rover_turn_assist::maneuvers;
using rover_turn_assist::teleop::executionView;

namespace
{
// 1 m forward along x, then 1 m in reverse on a left arc of radius 1 m, then 0.5 m forward.
mv::Path threeSegments()
{
  mv::PathBuilder b({0.0, 0.0, 0.0}, 0.4);
  b.drive(0.0, 1.0).drive(1.0, -1.0).drive(0.0, 0.5);
  return b.path();
}

double lengthOf(const std::vector<mv::Point2>& pairs)
{
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < pairs.size(); i += 2)
    l += std::hypot(pairs[i + 1].x_m - pairs[i].x_m, pairs[i + 1].y_m - pairs[i].y_m);
  return l;
}
}  // namespace

TEST(ExecutionView, SplitsThePathIntoDrivenRunningAndAhead)
{
  const mv::Path path = threeSegments();
  ASSERT_EQ(path.segments.size(), 3u);
  // 1.25 m of 2.5 m driven: the first segment and a quarter of the arc.
  const auto v = executionView(path, 1, 0.5, 0.05);
  EXPECT_NEAR(lengthOf(v.driven), 1.25, 0.06);
  EXPECT_NEAR(lengthOf(v.current), 0.75, 0.06);
  EXPECT_TRUE(v.ahead_reverse.empty());
  EXPECT_NEAR(lengthOf(v.ahead_forward), 0.5, 0.01);
  EXPECT_EQ(v.driven.size() % 2, 0u);
  EXPECT_NEAR(v.driven.front().x_m, 0.0, 1e-12);

  const auto start = executionView(path, 0, 0.0, 0.05);
  EXPECT_TRUE(start.driven.empty());
  EXPECT_NEAR(lengthOf(start.current), 1.0, 1e-6);
  EXPECT_GT(lengthOf(start.ahead_reverse), 0.9);

  const auto done = executionView(path, 7, 1.5, 0.05);  // clamped
  EXPECT_TRUE(done.current.empty() && done.ahead_forward.empty() && done.ahead_reverse.empty());
  EXPECT_NEAR(lengthOf(done.driven), 2.5, 0.06);
  EXPECT_TRUE(executionView(mv::Path{}, 0, 0.5).driven.empty());
  EXPECT_THROW(executionView(path, 0, 0.5, 0.0), std::invalid_argument);
}
