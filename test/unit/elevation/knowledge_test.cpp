#include <gtest/gtest.h>

#include <set>

#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/elevation/knowledge.h"

namespace el = rover_turn_assist::elevation;

namespace
{
el::ElevationMap map3x2()
{
  el::GridGeometry g;
  g.resolution_m = 0.5;
  g.width = 3;
  g.height = 2;
  g.origin_x_m = -1.0;
  g.origin_y_m = 2.0;
  el::ElevationMap m(g);
  m.frame_id = "odom";
  const float seen = static_cast<float>(el::Knowledge::MEASURED),
              unseen = static_cast<float>(el::Knowledge::NEVER_SEEN);
  m.add(el::layer::KNOWLEDGE) = {unseen, seen, unseen, seen, unseen, unseen};
  return m;
}
}  // namespace

TEST(Knowledge, GridKeepsTheGeometryAndGivesEveryValueItsOwnColour)
{
  auto m = map3x2();
  m.layer(el::layer::KNOWLEDGE)[4] = static_cast<float>(el::Knowledge::INTERPOLATED);
  m.layer(el::layer::KNOWLEDGE)[5] = 42.0f;  // not a Knowledge
  const auto g = el::knowledgeGrid(m);
  EXPECT_EQ(g.frame_id, "odom");
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_DOUBLE_EQ(g.resolution_m, 0.5);
  EXPECT_DOUBLE_EQ(g.origin_x_m, -1.0);
  EXPECT_DOUBLE_EQ(g.origin_y_m, 2.0);
  const auto v = [](el::Knowledge k) { return el::knowledgeValue(k); };
  EXPECT_EQ(g.data, (std::vector<std::int8_t>{v(el::Knowledge::NEVER_SEEN), v(el::Knowledge::MEASURED),
                                              v(el::Knowledge::NEVER_SEEN), v(el::Knowledge::MEASURED),
                                              v(el::Knowledge::INTERPOLATED), v(el::Knowledge::NEVER_SEEN)}));
  // rviz's costmap palette: 0 is transparent, 1..98 one blue-red ramp, 99, 100, 101..127 (one
  // green), -1, and -128..-2 (one red-yellow ramp); distinct values in distinct colour bands or
  // far apart on a ramp.
  std::set<int> values;
  for (int k = 0; k <= static_cast<int>(el::Knowledge::BOUNDED); ++k)
  {
    const int value = v(static_cast<el::Knowledge>(k));
    EXPECT_NE(value, 0) << "transparent in rviz";
    values.insert(value);
  }
  EXPECT_EQ(values.size(), 8u);
  EXPECT_EQ(v(el::Knowledge::NEVER_SEEN), -1) << "rviz's own colour for unknown";
  int green = 0;
  for (int value : values)
    green += value >= 101;
  EXPECT_EQ(green, 1) << "101..127 all draw in the same green";
}

TEST(Knowledge, MissingLayersAreDataErrors)
{
  el::GridGeometry g;
  g.width = g.height = 1;
  el::ElevationMap m(g);
  EXPECT_THROW(el::knowledgeGrid(m), rover_turn_assist::DataError);
}
