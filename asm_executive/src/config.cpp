/// @file config.cpp
/// ExecutiveConfig defaults and lookups.
#include <sstream>

#include "asm_executive/config.h"

namespace asm_executive
{
RetryLimits ExecutiveConfig::defaultRetryLimits()
{
  return {
      {FailureType::BLOCKED, 2},
      {FailureType::STALLED, 2},
      {FailureType::MARKERS_NOT_VISIBLE, 3},
      {FailureType::MISALIGNED, 2},
      {FailureType::GRASP_FAILED, 2},
      {FailureType::COLLISION_STOP, 1},
      {FailureType::TIMEOUT, 1},
      {FailureType::BRACE_FAILED, 1},
      {FailureType::REPOSITION_FAILED, 1},
      {FailureType::CONNECTION_FAILED, 1},
  };
}

const RetryLimits& ExecutiveConfig::retryLimitsFor(BehaviourKind kind) const
{
  const auto k = behaviour_retry_limits.find(kind);
  return k == behaviour_retry_limits.end() ? retry_limits : k->second;
}

double ExecutiveConfig::timeoutFor(BehaviourKind kind) const
{
  const auto t = timeouts.find(kind);
  return t == timeouts.end() || t->second <= 0.0 ? 0.0 : t->second;
}

std::string ExecutiveConfig::describe() const
{
  std::ostringstream s;
  s << "retry limits: " << describeLimits(retry_limits) << "\n";
  for (const auto& k : behaviour_retry_limits)
    s << "retry limits of " << behaviourKindName(k.first) << ": " << describeLimits(k.second)
      << "\n";
  s << "retry delay: " << retry_delay << " s\n";
  for (const auto& t : timeouts)
    s << "timeout of " << behaviourKindName(t.first) << ": " << t.second << " s\n";
  s << "max repairs per step: " << max_repairs_per_step << "\n";
  s << "max re-plans: " << max_replans << "\n";
  s << "operator mode: " << (operator_mode ? "on" : "off") << "\n";
  s << "operator only:";
  for (FailureType t : operator_only)
    s << " " << failureTypeName(t);
  s << "\ncrane parallel: " << (crane_parallel ? "on" : "off") << "\n";
  s << "align before grasp: " << (align_before_grasp ? "on" : "off") << "\n";
  s << "align before docking: " << (dock_align ? "on" : "off") << "\n";
  s << "align on the way, from " << pre_align_distance
    << " m before the run-in point: " << (dock_align && pre_align_distance > 0 ? "on" : "off")
    << "\n";
  s << "align on the way, every " << align_interval
    << " m of path: " << (dock_align && align_interval > 0 ? "on" : "off") << "\n";
  s << "align on any marker before retrying a blocked Goto or a blind Align: "
    << (relocalise_on_retry ? "on" : "off") << "\n";
  s << "turn and look around when that Align sees nothing (without a load): "
    << (relocalise_on_retry && look_around ? "on" : "off") << "\n";
  s << "back out " << look_back_distance << " m and look again before retrying a blind docking "
    << "Align: " << (dock_align && look_back_distance > 0 ? "on" : "off") << "\n";
  s << "pick up a dropped component where it fell: up to " << pickup_attempts << " times\n";
  s << "drive back to the end of the drive before manipulating when the Align finds the base more "
       "than "
    << redock_distance << " m or " << redock_yaw
    << " rad from it: " << (redock_distance > 0 ? "on" : "off") << "\n";
  return s.str();
}

}  // namespace asm_executive
