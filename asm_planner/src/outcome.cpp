#include "asm_planner/outcome.h"

namespace asm_planner
{
const char* statusName(StatusCode code)
{
  switch (code)
  {
    case StatusCode::SUCCESS:
      return "SUCCESS";
    case StatusCode::INFEASIBLE:
      return "INFEASIBLE";
    case StatusCode::INVALID_GOAL:
      return "INVALID_GOAL";
    case StatusCode::NO_REPAIR:
      return "NO_REPAIR";
    case StatusCode::IMPASSABLE:
      return "IMPASSABLE";
    case StatusCode::UNKNOWN_PLAN:
      return "UNKNOWN_PLAN";
    case StatusCode::INVALID_REQUEST:
      return "INVALID_REQUEST";
    case StatusCode::TIMEOUT:
      return "TIMEOUT";
  }
  return "UNKNOWN";
}

}  // namespace asm_planner
