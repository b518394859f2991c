#include "rover_turn_assist/maneuvers/plan_report.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "rover_turn_assist/common/errors.h"

namespace rover_turn_assist::maneuvers
{
std::string reportJson(const ManeuverResult& result, const std::string& error_code, const std::string& method_name)
{
  using nlohmann::json;
  const bool ok = error_code == "OK";
  json j;
  j["success"] = ok;
  j["error"] = error_code;
  j["message"] = result.message;
  j["method"] = method_name;
  j["holonomic_waypoints"] = json::array();
  for (const auto& p : result.holonomic)
    j["holonomic_waypoints"].push_back({p.x_m, p.y_m});
  j["segments"] = json::array();
  j["poses"] = json::array();
  if (ok)
  {
    for (const auto& s : result.path.segments)
      j["segments"].push_back({{"type", s.type == SegmentType::Arc ? "ARC" : "STRAIGHT"},
                               {"direction", s.direction},
                               {"steering", s.steering_rad},
                               {"curvature", s.curvature_1pm},
                               {"length", s.length_m},
                               {"start", {s.start.x_m, s.start.y_m, s.start.yaw_rad}}});
    for (const auto& s : samplePath(result.path, REPORT_POSE_STEP_M))
      j["poses"].push_back({s.pose.x_m, s.pose.y_m, s.pose.yaw_rad, s.direction});
  }
  const auto& m = result.metrics;
  j["metrics"] = {{"length_m", m.length_m},
                  {"cusps", m.cusps},
                  {"max_curvature", m.max_curvature_1pm},
                  {"min_clearance_m", m.min_clearance_m},
                  {"planning_ms", 1e3 * m.planning_time_s},
                  {"duration_s", m.duration_s}};
  return j.dump(2) + "\n";
}

void writeReportPng(const std::string& path, const common::OccupancyGrid& grid, const VehicleModel& vehicle,
                    const ManeuverResult& result)
{
  // Enough pixels per cell for footprints to be visible on small maps, bounded for large ones.
  const int scale = std::clamp(1000 / std::max(grid.width, grid.height), 1, 16);
  cv::Mat img(grid.height * scale, grid.width * scale, CV_8UC3);
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx)
    {
      const int v = grid.at(cx, cy);
      const cv::Scalar colour = v < 0     ? cv::Scalar(160, 160, 160)
                                : v >= 50 ? cv::Scalar(0, 0, 0)
                                          : cv::Scalar(255, 255, 255);
      const int row = (grid.height - 1 - cy) * scale;
      cv::rectangle(img, cv::Rect(cx * scale, row, scale, scale), colour, cv::FILLED);
    }
  auto px = [&](double x, double y) {
    return cv::Point(
        static_cast<int>(std::lround((x - grid.origin_x_m) / grid.resolution_m * scale)),
        static_cast<int>(std::lround(grid.height * scale - (y - grid.origin_y_m) / grid.resolution_m * scale)));
  };
  for (std::size_t i = 1; i < result.holonomic.size(); ++i)
    cv::line(img, px(result.holonomic[i - 1].x_m, result.holonomic[i - 1].y_m),
             px(result.holonomic[i].x_m, result.holonomic[i].y_m), cv::Scalar(255, 0, 0), 2, cv::LINE_AA);
  if (!result.path.empty())
  {
    const double hw = vehicle.footprint_half_width_m;
    // A footprint every 20 cm keeps the picture readable; every segment end is drawn as well.
    for (const auto& s : samplePath(result.path, 0.2))
    {
      const double c = std::cos(s.pose.yaw_rad), sn = std::sin(s.pose.yaw_rad);
      std::vector<cv::Point> corners;
      for (auto [lx, ly] : {std::pair{vehicle.footprint_min_x_m, -hw}, std::pair{vehicle.footprint_max_x_m, -hw},
                            std::pair{vehicle.footprint_max_x_m, hw}, std::pair{vehicle.footprint_min_x_m, hw}})
        corners.push_back(px(s.pose.x_m + lx * c - ly * sn, s.pose.y_m + lx * sn + ly * c));
      cv::polylines(img, corners, true, s.direction > 0 ? cv::Scalar(0, 160, 0) : cv::Scalar(0, 0, 220), 1,
                    cv::LINE_AA);
    }
    const auto samples = samplePath(result.path, REPORT_POSE_STEP_M);
    for (std::size_t i = 1; i < samples.size(); ++i)
      cv::line(img, px(samples[i - 1].pose.x_m, samples[i - 1].pose.y_m), px(samples[i].pose.x_m, samples[i].pose.y_m),
               cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    const auto& segs = result.path.segments;
    for (std::size_t i = 1; i < segs.size(); ++i)
      if (segs[i].direction != segs[i - 1].direction)
        cv::circle(img, px(segs[i].start.x_m, segs[i].start.y_m), 5, cv::Scalar(255, 0, 255), 2, cv::LINE_AA);
  }
  bool written = false;
  try
  {
    written = cv::imwrite(path, img);
  }
  catch (const cv::Exception& e)
  {
    throw IoError("cannot write '" + path + "': " + e.what());
  }
  if (!written)
    throw IoError("cannot write '" + path + "'");
}
}  // namespace rover_turn_assist::maneuvers
