// bench_cloud --output FILE.json: assembling one sweep (91 scans x 682 rays, tf lookups included)
// against laser_geometry's transformLaserScanToPointCloud on the same scans and tf, same run.
#include <laser_geometry/laser_geometry.h>
#include <sys/utsname.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2/buffer_core.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rover_turn_assist/cloud/sweep_assembler.h"
#include "rover_turn_assist/nodes/cloud_assembler_node.h"
#include "synthetic_sweep.h"
#include "tf_stamped.h"

#include "bench_stats.h"

namespace rc = rover_turn_assist::cloud;
using rover_turn_assist::cloud::test::stamped;
namespace rn = rover_turn_assist::nodes;

namespace
{}  // namespace

int main(int argc, char** argv)
{
  const auto cli = rover_turn_assist::bench::parseArgs(argc, argv, "cloud");
  if (!cli)
    return 2;
  const auto g =
      rover_turn_assist::common::vehicleGeometryFromUrdfFile(std::string(RTA_SOURCE_DIR) + "/urdf/outdoor_merlin.urdf");
  const auto sweep = rc::test::synthesiseSweep(g, 91, {{3.0, -3.0, 3.0, 1.0}}, {{1.5, 1.0}, {-1.5, 1.0}});

  // tf as on the rover: odom -> base_link at 50 Hz (driving at 0.1 m/s), the tilt joint per scan.
  tf2::BufferCore tf(ros::Duration(100.0));
  const double t0 = 100.0, scan_period = 0.2;
  tf.setTransform(stamped(tf2::Transform(tf2::Quaternion::getIdentity(), tf2::Vector3(0.45, 0, 0.35)), "base_link",
                          "tilt_base", ros::Time(0.0)),
                  "urdf", true);
  for (double t = t0 - 1.0; t < t0 + scan_period * 92; t += 0.02)
    tf.setTransform(stamped(tf2::Transform(tf2::Quaternion(tf2::Vector3(0, 0, 1), 0.01 * (t - t0)),
                                           tf2::Vector3(0.1 * (t - t0), 0, 0)),
                            "odom", "base_link", ros::Time(t)),
                    "bridge");
  std::vector<sensor_msgs::LaserScan> scans;
  for (std::size_t k = 0; k < sweep.size(); ++k)
  {
    const double t = t0 + scan_period * k;
    for (double ts : {t - 0.04, t + 0.14})
      tf.setTransform(stamped(tf2::Transform(tf2::Quaternion(tf2::Vector3(0, -1, 0), sweep[k].tilt_rad)), "tilt_base",
                              "laser", ros::Time(ts)),
                      "rsp");
    sensor_msgs::LaserScan s;
    s.header.frame_id = "laser";
    s.header.stamp = ros::Time(t);
    s.angle_min = static_cast<float>(sweep[k].rays.angle_min_rad);
    s.angle_increment = static_cast<float>(sweep[k].rays.angle_increment_rad);
    s.angle_max = s.angle_min + s.angle_increment * 681;
    s.time_increment = static_cast<float>(sweep[k].rays.time_increment_s);
    s.scan_time = 0.1f;
    s.range_min = 0.02f;
    s.range_max = 5.6f;
    s.ranges = sweep[k].rays.ranges_m;
    scans.push_back(s);
  }
  const rn::TiltReference tilt = rn::TiltReference::fromGeometry(g);

  using Clock = std::chrono::steady_clock;
  const int repeats = 200;
  std::vector<double> ours_ms, anchor_ms;
  std::size_t ours_points = 0, anchor_points = 0;
  laser_geometry::LaserProjection projector;
  for (int r = 0; r < repeats; ++r)
  {
    // Interleaved so that both see the same machine state.
    auto a = Clock::now();
    rc::SweepAssembler assembler(rc::SweepAssembler::Config{});
    for (const auto& s : scans)
    {
      std::vector<rc::SweepPoint> pts;
      rn::projectLaserScan(s, tf, "odom", tilt, pts);
      assembler.addScan(s.header.stamp.toNSec(), std::move(pts));
    }
    rc::SweepSpec spec;
    spec.start_ns = scans.front().header.stamp.toNSec();
    spec.end_ns = scans.back().header.stamp.toNSec() + 100000000ull;
    spec.scan_count = static_cast<std::uint32_t>(scans.size());
    assembler.addSweep(spec, spec.end_ns);
    const auto ready = assembler.poll(spec.end_ns);
    const sensor_msgs::PointCloud2 msg = rn::toPointCloud2(ready.at(0), "odom");
    ours_points = msg.width;
    ours_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - a).count());

    a = Clock::now();
    anchor_points = 0;
    for (const auto& s : scans)
    {
      sensor_msgs::PointCloud2 cloud;
      projector.transformLaserScanToPointCloud("odom", s, cloud, tf, -1.0, laser_geometry::channel_option::None);
      anchor_points += cloud.width;
    }
    anchor_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - a).count());
  }
  namespace rb = rover_turn_assist::bench;
  const nlohmann::json result =
      rb::entry("assemble sweep 91 scans x 682 rays incl. tf", "ms", ours_ms,
                "laser_geometry::LaserProjection::transformLaserScanToPointCloud (tf2::BufferCore, high fidelity) on "
                "the same 91 scans, one cloud per scan, no channels",
                rb::stats(anchor_ms).median, "<= 5 ms",
                "ours: 4 tf lookups per scan (odom and tilt_base at first and last ray), per-ray slerp, tilt and time "
                "fields, sweep gathering and PointCloud2; " +
                    std::to_string(ours_points) + " points (laser_geometry " + std::to_string(anchor_points) + ")");
  if (!rb::writeResults("cloud", nlohmann::json::array({result}), cli->output))
    return 1;
  return 0;
}
