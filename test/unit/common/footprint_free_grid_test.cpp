// The rover's footprint is free for planning where it stands (issue 23).
#include <gtest/gtest.h>

#include <cmath>

#include "rover_turn_assist/common/footprint_free_grid.h"

using rover_turn_assist::common::BodyRect;
using rover_turn_assist::common::FootprintFreeGrid;
using rover_turn_assist::common::markFootprintFree;
using rover_turn_assist::common::OccupancyGrid;

namespace
{
/// 2 m x 2 m at 1 cm around the origin: unknown, with a lethal column at x in [0.30, 0.32).
OccupancyGrid grid()
{
  OccupancyGrid g;
  g.width = g.height = 200;
  g.origin_x_m = g.origin_y_m = -1.0;
  g.data.assign(200 * 200, OccupancyGrid::UNKNOWN);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 130; cx < 132; ++cx)
      g.at(cx, cy) = OccupancyGrid::LETHAL;
  return g;
}

std::int8_t at(const OccupancyGrid& g, double x, double y)
{
  int cx, cy;
  g.worldToCell(x, y, cx, cy);
  return g.at(cx, cy);
}

const BodyRect FOOTPRINT{-0.11, 0.25, -0.22, 0.22};
}  // namespace

TEST(FootprintFree, FootprintCellsFreeRingOnlyWhereUnknown)
{
  OccupancyGrid g = grid();
  EXPECT_GT(markFootprintFree(g, FOOTPRINT, 0.05, 0.0, 0.0, 0.0), 0);
  EXPECT_EQ(at(g, 0.0, 0.0), OccupancyGrid::FREE);
  EXPECT_EQ(at(g, 0.245, 0.215), OccupancyGrid::FREE);  // footprint corner
  EXPECT_EQ(at(g, 0.0, 0.26), OccupancyGrid::FREE);     // unknown ring cell
  EXPECT_EQ(at(g, 0.0, 0.30), OccupancyGrid::UNKNOWN);  // beyond the ring
  EXPECT_EQ(at(g, 0.305, 0.0), OccupancyGrid::LETHAL);  // obstacle in the ring stays
  // Standing on the column (at x = 0.31, turned by 90 deg): the cells under the footprint are free
  // whatever the map says, the rest of the column stays.
  EXPECT_GT(markFootprintFree(g, FOOTPRINT, 0.0, 0.31, 0.0, M_PI / 2), 0);
  EXPECT_EQ(at(g, 0.305, 0.1), OccupancyGrid::FREE);
  EXPECT_EQ(at(g, 0.305, 0.4), OccupancyGrid::LETHAL);
}

TEST(FootprintFree, RemarksOnlyWhenTheRoverMoved)
{
  FootprintFreeGrid f(FOOTPRINT, 0.0);
  EXPECT_FALSE(f.hasMap());
  EXPECT_FALSE(f.update(0.0, 0.0, 0.0));  // no map yet
  f.setReceived(grid());                  // marked at the last pose
  EXPECT_EQ(at(f.grid(), 0.0, 0.0), OccupancyGrid::FREE);
  EXPECT_FALSE(f.update(0.004, 0.0, 0.0));  // within half a cell
  EXPECT_TRUE(f.update(0.5, 0.0, 0.0));
  EXPECT_EQ(at(f.grid(), 0.5, 0.0), OccupancyGrid::FREE);
  EXPECT_EQ(at(f.grid(), 0.0, -0.15), OccupancyGrid::UNKNOWN);  // the old place is as received
  EXPECT_TRUE(f.update(0.5, 0.0, 0.02));                        // turned by more than half a degree
}
