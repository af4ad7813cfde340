/// @file outcome.h
/// Typed outcomes: every planner result is a status code with a human message, never a bare bool.
#pragma once

#include <string>

namespace asm_planner
{
/// Status codes shared by the core, the CLIs and (later) asm_msgs. Values are stable.
enum class StatusCode
{
  SUCCESS = 0,
  INFEASIBLE = 1,       ///< no plan exists (every candidate edge impassable or none symbolic)
  INVALID_GOAL = 2,     ///< the goal file or its content is malformed
  NO_REPAIR = 3,        ///< a failed step has no other parameterisation
  IMPASSABLE = 4,       ///< an edge was evaluated and cannot be executed
  UNKNOWN_PLAN = 5,     ///< a request names a plan the planner never issued
  INVALID_REQUEST = 6,  ///< a request is malformed (bad step index, invalid state, ...)
  TIMEOUT = 7,          ///< the time limit ran out before an answer
};

/// Upper-case name of a code, as printed in JSON ("SUCCESS", "INFEASIBLE", ...).
const char* statusName(StatusCode code);

/// A status code with the message that explains it.
struct Outcome
{
  StatusCode code = StatusCode::SUCCESS;
  std::string message;

  bool ok() const { return code == StatusCode::SUCCESS; }
  static Outcome success(std::string msg = {}) { return {StatusCode::SUCCESS, std::move(msg)}; }
  static Outcome failure(StatusCode c, std::string msg) { return {c, std::move(msg)}; }
};

}  // namespace asm_planner
