/// @file types.cpp
/// Names and one-line descriptions of the plain-data types, failures and decisions.
#include <chrono>
#include <cstdio>
#include <sstream>

#include "asm_executive/clock.h"
#include "asm_executive/failure.h"
#include "asm_executive/operator_interface.h"
#include "asm_executive/types.h"
#include "asm_executive/world_state.h"

namespace asm_executive
{
namespace
{
const std::pair<InFlight::Op, const char*> IN_FLIGHT_NAMES[] = {
    {InFlight::Op::NONE, "NONE"},
    {InFlight::Op::GRASP, "GRASP"},
    {InFlight::Op::INSTALL, "INSTALL"},
    {InFlight::Op::PLACE, "PLACE"},
};
}  // namespace

const char* inFlightOpName(InFlight::Op op)
{
  for (const auto& [o, name] : IN_FLIGHT_NAMES)
    if (o == op)
      return name;
  return "NONE";
}

bool parseInFlightOp(const std::string& name, InFlight::Op& op)
{
  for (const auto& [o, n] : IN_FLIGHT_NAMES)
    if (name == n)
    {
      op = o;
      return true;
    }
  return false;
}

const char* outcomeName(OutcomeCode code)
{
  switch (code)
  {
    case OutcomeCode::SUCCESS:
      return "SUCCESS";
    case OutcomeCode::INFEASIBLE:
      return "INFEASIBLE";
    case OutcomeCode::INVALID_GOAL:
      return "INVALID_GOAL";
    case OutcomeCode::NO_REPAIR:
      return "NO_REPAIR";
    case OutcomeCode::IMPASSABLE:
      return "IMPASSABLE";
    case OutcomeCode::UNKNOWN_PLAN:
      return "UNKNOWN_PLAN";
    case OutcomeCode::INVALID_REQUEST:
      return "INVALID_REQUEST";
    case OutcomeCode::TIMEOUT:
      return "TIMEOUT";
  }
  return "UNKNOWN";
}

const char* setupKindName(SetupKind kind)
{
  return kind == SetupKind::RETURN_COMPONENT ? "ReturnComponent" : "ReleaseBrace";
}

bool parseSetupKind(const std::string& name, SetupKind& kind)
{
  if (name == "ReturnComponent")
    kind = SetupKind::RETURN_COMPONENT;
  else if (name == "ReleaseBrace")
    kind = SetupKind::RELEASE_BRACE;
  else
    return false;
  return true;
}

std::string describeStep(const StepParams& step)
{
  std::ostringstream s;
  s << step.component_id << " (index " << step.component << "), approach " << step.approach << ", "
    << step.retrieve_path.size() << "+" << step.install_path.size() << " waypoints, "
    << step.connections.size() << " connections";
  if (step.brace.needed)
    s << ", brace " << step.brace.component_id;
  if (step.reposition.needed)
    s << ", reposition (" << step.reposition.dx << ", " << step.reposition.dy << ")";
  return s.str();
}

std::string describeSetupTask(const SetupTaskParams& task)
{
  std::ostringstream s;
  s << setupKindName(task.kind) << " " << task.component_id;
  if (task.kind == SetupKind::RETURN_COMPONENT)
    s << " (" << task.path.size() << " waypoints to slot " << task.slot.x << ", " << task.slot.y
      << ")";
  return s.str();
}

namespace
{
struct TypeName
{
  FailureType type;
  const char* name;
};
const TypeName TYPE_NAMES[] = {
    {FailureType::BLOCKED, "BLOCKED"},
    {FailureType::STALLED, "STALLED"},
    {FailureType::MARKERS_NOT_VISIBLE, "MARKERS_NOT_VISIBLE"},
    {FailureType::GRASP_FAILED, "GRASP_FAILED"},
    {FailureType::MISALIGNED, "MISALIGNED"},
    {FailureType::BRACE_FAILED, "BRACE_FAILED"},
    {FailureType::REPOSITION_FAILED, "REPOSITION_FAILED"},
    {FailureType::CONNECTION_FAILED, "CONNECTION_FAILED"},
    {FailureType::COLLISION_STOP, "COLLISION_STOP"},
    {FailureType::TIMEOUT, "TIMEOUT"},
    {FailureType::PREEMPTED, "PREEMPTED"},
    {FailureType::DROPPED, "DROPPED"},
    {FailureType::ESTOP, "ESTOP"},
    {FailureType::UNAVAILABLE, "UNAVAILABLE"},
    {FailureType::PLANNER_UNAVAILABLE, "PLANNER_UNAVAILABLE"},
    {FailureType::ABORTED, "ABORTED"},
    {FailureType::INTERNAL, "INTERNAL"},
};
}  // namespace

const char* failureTypeName(FailureType type)
{
  for (const TypeName& t : TYPE_NAMES)
    if (t.type == type)
      return t.name;
  return "INTERNAL";
}

bool parseFailureType(const std::string& name, FailureType& type)
{
  for (const TypeName& t : TYPE_NAMES)
    if (name == t.name)
    {
      type = t.type;
      return true;
    }
  return false;
}

const std::vector<FailureType>& allFailureTypes()
{
  static const std::vector<FailureType> ALL = []
  {
    std::vector<FailureType> v;
    for (const TypeName& t : TYPE_NAMES)
      v.push_back(t.type);
    return v;
  }();
  return ALL;
}

Failure Failure::make(FailureType type, std::string message)
{
  Failure f;
  f.type = type;
  f.message = std::move(message);
  return f;
}

std::string Failure::describe() const
{
  std::ostringstream s;
  s << failureTypeName(type);
  if (!behaviour.empty())
    s << " in " << behaviour;
  if (!subtask.empty())
    s << " of " << subtask;
  if (step >= 0)
    s << ", step " << step + 1;
  if (!component_id.empty())
    s << " (" << component_id << ")";
  if (!message.empty())
    s << ": " << message;
  for (const std::string& h : history)
    s << " [" << h << "]";
  return s.str();
}

double SteadyClock::now() const
{
  using std::chrono::steady_clock;
  return std::chrono::duration<double>(steady_clock::now().time_since_epoch()).count();
}

const char* decisionKindName(DecisionKind kind)
{
  switch (kind)
  {
    case DecisionKind::PENDING:
      return "PENDING";
    case DecisionKind::RETRY:
      return "RETRY";
    case DecisionKind::DONE_BY_HAND:
      return "DONE_BY_HAND";
    case DecisionKind::ABORT:
      return "ABORT";
  }
  return "PENDING";
}

Decision Decision::retry()
{
  Decision d;
  d.kind = DecisionKind::RETRY;
  return d;
}

Decision Decision::doneByHand(std::vector<int> installed, int carried, int braced)
{
  Decision d;
  d.kind = DecisionKind::DONE_BY_HAND;
  d.installed = std::move(installed);
  d.carried = carried;
  d.braced = braced;
  return d;
}

Decision Decision::abort(std::string note)
{
  Decision d;
  d.kind = DecisionKind::ABORT;
  d.note = std::move(note);
  return d;
}

}  // namespace asm_executive
