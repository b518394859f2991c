// smooth: Jiang, Seneviratne & Earles 1999 as the thesis describes it (4.3): the construction of
// maneuvers/jiang_smooth.h over the holonomic paths, shortest first (docs/maneuvers.md, "Jiang et al.").
#include <string>

#include "methods.h"
#include "rover_turn_assist/common/errors.h"
#include "rover_turn_assist/maneuvers/jiang_smooth.h"

namespace rover_turn_assist::maneuvers
{
namespace
{
// jiangSmooth's messages start "jiang: "; the customiser names the method.
std::string asSmooth(const std::string& jiang_message)
{
  const std::string prefix = "jiang: ";
  return jiang_message.rfind(prefix, 0) == 0 ? jiang_message.substr(prefix.size()) : jiang_message;
}
}  // namespace

Attempt planSmooth(const PlanningContext& ctx, const MethodRequest& request)
{
  Attempt a;
  if (request.paths.empty())
  {
    a.reason = "smooth needs a holonomic path and there is none";
    return a;
  }
  JiangConfig config;
  config.max_subdivision_depth = ctx.config.max_subdivision_depth;
  try
  {
    const JiangResult r =
        jiangSmoothAlternatives(ctx.vehicle, ctx.checker, request.start, request.goal, request.paths, config);
    if (!r.ok)
    {
      a.reason = "smooth: " + asSmooth(r.message);
      return a;
    }
    a.path = r.path;
    a.holonomic = request.paths[r.holonomic_index];
    a.detail = asSmooth(r.message);
  }
  catch (const DataError& e)
  {
    a.reason = "smooth: " + asSmooth(e.what());
  }
  return a;
}
}  // namespace rover_turn_assist::maneuvers
