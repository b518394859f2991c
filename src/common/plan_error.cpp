#include "rover_turn_assist/common/plan_error.h"

namespace rover_turn_assist::common
{
const char* toString(PlanError error)
{
  switch (error)
  {
    case PlanError::Ok: return "OK";
    case PlanError::StartInvalid: return "START_INVALID";
    case PlanError::GoalInvalid: return "GOAL_INVALID";
    case PlanError::StartInObstacle: return "START_IN_OBSTACLE";
    case PlanError::GoalInObstacle: return "GOAL_IN_OBSTACLE";
    case PlanError::GoalUnknown: return "GOAL_UNKNOWN";
    case PlanError::NoPath: return "NO_PATH";
    case PlanError::NoMap: return "NO_MAP";
  }
  return "UNKNOWN";
}
}  // namespace rover_turn_assist::common
