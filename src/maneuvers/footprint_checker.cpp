#include "rover_turn_assist/maneuvers/footprint_checker.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::maneuvers
{
FootprintChecker::FootprintChecker(const common::OccupancyGrid& grid, const VehicleModel& vehicle,
                                   const CheckerConfig& config)
  : grid_(grid),
    vehicle_(vehicle),
    config_(config)
{
  if (!grid.consistent())
    throw DataError("occupancy grid is inconsistent (size, resolution or data length)");
  if (config.lethal_threshold < 1 || config.lethal_threshold > 100)
    throw ConfigError("lethal_threshold must be in 1..100");
  half_length_m_ = 0.5 * (vehicle.footprint_max_x_m - vehicle.footprint_min_x_m);
  half_width_m_ = vehicle.footprint_half_width_m;
  centre_offset_m_ = 0.5 * (vehicle.footprint_max_x_m + vehicle.footprint_min_x_m);
  circle_radius_m_ = std::hypot(half_length_m_, half_width_m_);

  blocked_.resize(grid.data.size());
  for (std::size_t i = 0; i < grid.data.size(); ++i)
  {
    const int v = grid.data[i];
    blocked_[i] = v < 0 ? config.unknown_is_obstacle : v >= config.lethal_threshold;
  }
  // A one-cell blocked ring around the grid makes "outside" an obstacle for the distance transform.
  cv::Mat free_mask(grid.height + 2, grid.width + 2, CV_8UC1, cv::Scalar(0));
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx)
      free_mask.at<std::uint8_t>(cy + 1, cx + 1) = blocked_[static_cast<std::size_t>(cy) * grid.width + cx] ? 0 : 255;
  cv::Mat dist;
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance_m_.resize(grid.data.size());
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx)
      distance_m_[static_cast<std::size_t>(cy) * grid.width + cx] =
          dist.at<float>(cy + 1, cx + 1) * static_cast<float>(grid.resolution_m);
}

double FootprintChecker::obstacleDistanceM(double x_m, double y_m) const
{
  int cx, cy;
  grid_.worldToCell(x_m, y_m, cx, cy);
  if (blocked(cx, cy))
    return 0.0;
  // Centre-to-centre distance minus the largest offset of the point and of the obstacle's edge.
  const double d = distance_m_[static_cast<std::size_t>(cy) * grid_.width + cx] - grid_.resolution_m * M_SQRT1_2;
  return std::max(0.0, d);
}

template <typename Predicate>
bool FootprintChecker::overlapsCell(const Pose2& pose, Predicate is) const
{
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  return overlapsRect(pose.x_m + centre_offset_m_ * c, pose.y_m + centre_offset_m_ * s, c, s, half_length_m_,
                      half_width_m_, is);
}

template <typename Predicate>
bool FootprintChecker::overlapsRect(double px, double py, double c, double s, double hl, double hw, Predicate is) const
{
  const double res = grid_.resolution_m, r = 0.5 * res;
  const double ex = hl * std::abs(c) + hw * std::abs(s);
  const double ey = hl * std::abs(s) + hw * std::abs(c);
  int x0, y0, x1, y1;
  grid_.worldToCell(px - ex, py - ey, x0, y0);
  grid_.worldToCell(px + ex, py + ey, x1, y1);
  // Separating-axis test of the rectangle against each cell square; touching edges do not collide.
  constexpr double EPS = 1e-9;
  const double ru = r * (std::abs(c) + std::abs(s));
  for (int cy = y0; cy <= y1; ++cy)
  {
    const double qy = grid_.cellCenterY(cy) - py;
    if (std::abs(qy) >= ey + r - EPS)
      continue;
    for (int cx = x0; cx <= x1; ++cx)
    {
      if (!is(cx, cy))
        continue;
      const double qx = grid_.cellCenterX(cx) - px;
      if (std::abs(qx) >= ex + r - EPS)
        continue;
      if (std::abs(qx * c + qy * s) >= hl + ru - EPS)
        continue;
      if (std::abs(-qx * s + qy * c) >= hw + ru - EPS)
        continue;
      return true;
    }
  }
  return false;
}

bool FootprintChecker::blockedNear(double px, double py, double c, double s, double hl, double hw, double radius) const
{
  int pcx, pcy;
  grid_.worldToCell(px, py, pcx, pcy);
  // The cell holding the centre overlaps the interior.
  if (blocked(pcx, pcy))
    return true;
  // Every obstacle cell the rectangle touches has its centre within its circumcircle + half a cell
  // diagonal of the rectangle's centre, which itself lies within half a diagonal of its cell's
  // centre.
  const double res = grid_.resolution_m;
  if (distance_m_[static_cast<std::size_t>(pcy) * grid_.width + pcx] > radius + res * M_SQRT2 + 1e-9)
    return false;
  // Near an obstacle: the halves along the longer side, each on its own, down to a few cells,
  // then every cell. The halves tile the rectangle, so a cell overlaps its interior exactly when
  // it overlaps one half's: only the part near the obstacle visits cells.
  constexpr double LEAF_CELLS = 4.0;
  if (std::max(hl, hw) <= LEAF_CELLS * res)
    return overlapsRect(px, py, c, s, hl, hw, [this](int cx, int cy) { return blocked(cx, cy); });
  if (hl >= hw)
  {
    const double h = 0.5 * hl, rh = std::hypot(h, hw);
    return blockedNear(px - h * c, py - h * s, c, s, h, hw, rh) || blockedNear(px + h * c, py + h * s, c, s, h, hw, rh);
  }
  const double h = 0.5 * hw, rh = std::hypot(hl, h);
  return blockedNear(px + h * s, py - h * c, c, s, hl, h, rh) || blockedNear(px - h * s, py + h * c, c, s, hl, h, rh);
}

bool FootprintChecker::collides(const Pose2& pose) const
{
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  return blockedNear(pose.x_m + centre_offset_m_ * c, pose.y_m + centre_offset_m_ * s, c, s, half_length_m_,
                     half_width_m_, circle_radius_m_);
}

FootprintContact FootprintChecker::contact(const Pose2& pose) const
{
  const auto value = [this](int cx, int cy) { return grid_.data[static_cast<std::size_t>(cy) * grid_.width + cx]; };
  FootprintContact out;
  out.outside = overlapsCell(pose, [this](int cx, int cy) { return !grid_.inside(cx, cy); });
  out.unknown = overlapsCell(pose, [&](int cx, int cy) { return grid_.inside(cx, cy) && value(cx, cy) < 0; });
  out.lethal = overlapsCell(
      pose, [&](int cx, int cy) { return grid_.inside(cx, cy) && value(cx, cy) >= config_.lethal_threshold; });
  return out;
}

double FootprintChecker::sampleStepM() const { return std::min(0.02, 0.5 * grid_.resolution_m); }

bool FootprintChecker::pathFree(const Path& path) const
{
  // Most rejected paths collide over a stretch: a coarse pass finds that cheaply. Acceptance
  // always rests on the fine pass, the contract (planning.md 6.4): every sample, <= half a cell.
  // Walking the samples rather than listing them lets a collision stop a pass at once.
  const auto free = [this](const PathSample& s) { return !collides(s.pose); };
  return visitSamples(path, 8.0 * sampleStepM(), free) && visitSamples(path, sampleStepM(), free);
}

double FootprintChecker::clearanceM(const Pose2& pose) const
{
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const double step = grid_.resolution_m;
  double best = std::numeric_limits<double>::infinity();
  auto visit = [&](double lx, double ly) {
    best = std::min(best, obstacleDistanceM(pose.x_m + lx * c - ly * s, pose.y_m + lx * s + ly * c));
  };
  const double x0 = vehicle_.footprint_min_x_m, x1 = vehicle_.footprint_max_x_m, hw = half_width_m_;
  const int nx = std::max(1, static_cast<int>(std::ceil((x1 - x0) / step)));
  const int ny = std::max(1, static_cast<int>(std::ceil(2.0 * hw / step)));
  for (int i = 0; i <= nx; ++i)
  {
    visit(x0 + (x1 - x0) * i / nx, -hw);
    visit(x0 + (x1 - x0) * i / nx, hw);
  }
  for (int j = 0; j <= ny; ++j)
  {
    visit(x0, -hw + 2.0 * hw * j / ny);
    visit(x1, -hw + 2.0 * hw * j / ny);
  }
  return best;
}
}  // namespace rover_turn_assist::maneuvers
