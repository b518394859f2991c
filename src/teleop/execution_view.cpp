#include "rover_turn_assist/teleop/execution_view.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rover_turn_assist::teleop
{
ExecutionView executionView(const maneuvers::Path& path, std::uint32_t segment_index, double progress, double step_m)
{
  if (!(step_m > 0.0))
    throw std::invalid_argument("execution view: step_m must be > 0");
  ExecutionView view;
  if (path.empty())
    return view;
  const double p = std::isfinite(progress) ? std::clamp(progress, 0.0, 1.0) : 0.0;
  const double driven_m = p * path.lengthM();
  const std::size_t running = std::min<std::size_t>(segment_index, path.segments.size() - 1);
  double s0 = 0.0;  // path length at the start of the segment
  for (std::size_t i = 0; i < path.segments.size(); ++i)
  {
    const auto& seg = path.segments[i];
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length_m / step_m)));
    maneuvers::Pose2 a = seg.start;
    for (int k = 1; k <= n; ++k)
    {
      const double along = seg.length_m * k / n;
      const maneuvers::Pose2 b = maneuvers::integrate(seg.start, seg.curvature_1pm, seg.direction * along);
      // A piece counts as driven once its middle is behind the rover.
      const double middle = s0 + seg.length_m * (k - 0.5) / n;
      auto& list = middle <= driven_m  ? view.driven
                   : i <= running      ? view.current
                   : seg.direction > 0 ? view.ahead_forward
                                       : view.ahead_reverse;
      list.push_back({a.x_m, a.y_m});
      list.push_back({b.x_m, b.y_m});
      a = b;
    }
    s0 += seg.length_m;
  }
  return view;
}
}  // namespace rover_turn_assist::teleop
