/// @file fault_io.cpp
/// Fault names, validation and the LCM conversions (no transport).
#include "asm_sim/fault_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace asm_sim
{
namespace
{
const char* const TRIGGER_NAMES[] = {"NOW", "NEXT_BEHAVIOUR", "AT_STEP", "AFTER_TIME",
                                     "AT_BEHAVIOUR_STEP"};

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string number(double x)
{
  std::string s = std::to_string(x);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.')
    s.pop_back();
  return s;
}
}  // namespace

const char* triggerName(FaultTrigger trigger)
{
  return TRIGGER_NAMES[static_cast<int>(trigger)];
}

bool triggerFromName(const std::string& name, FaultTrigger& trigger)
{
  for (int i = 0; i <= static_cast<int>(FaultTrigger::AT_BEHAVIOUR_STEP); ++i)
    if (name == TRIGGER_NAMES[i])
    {
      trigger = static_cast<FaultTrigger>(i);
      return true;
    }
  return false;
}

bool behaviourFromName(const std::string& name, BehaviourKind& kind)
{
  const std::string n = lower(name);
  for (BehaviourKind k : {BehaviourKind::GOTO, BehaviourKind::ALIGN, BehaviourKind::MANIPULATE,
                          BehaviourKind::BRACE, BehaviourKind::REPOSITION})
    if (n == behaviourName(k))
    {
      kind = k;
      return true;
    }
  return false;
}

std::vector<std::string> faultParamNames(FaultType type)
{
  switch (type)
  {
    case FaultType::TRANSIENT_OBSTACLE:
    case FaultType::PERMANENT_OBSTACLE:
      return {"distance", "size", "height", "x", "y"};
    case FaultType::GRASP_FAILURE:
      return {"offset"};
    case FaultType::DROP_IN_TRANSIT:
      return {"delay"};
    case FaultType::MISALIGNED_PLACEMENT:
      return {"dx", "dy", "dyaw"};
    default:
      return {};
  }
}

std::string checkFault(const Fault& fault, const asm_planner::AssemblyModel* model)
{
  const std::vector<std::string> known = faultParamNames(fault.type);
  for (const auto& [name, value] : fault.params)
  {
    if (std::find(known.begin(), known.end(), name) == known.end())
    {
      std::string list;
      for (const auto& k : known)
        list += (list.empty() ? "" : ", ") + k;
      return "params." + name + ": not a parameter of " + faultTypeName(fault.type) +
             (list.empty() ? " (it takes none)" : " (it takes " + list + ")");
    }
    if (!std::isfinite(value))
      return "params." + name + ": not a finite number";
  }
  for (const char* positive : {"size", "height"})
    if (fault.params.count(positive) && !(fault.params.at(positive) > 0.0))
      return std::string("params.") + positive + ": must be > 0";
  for (const char* nonneg : {"distance", "delay", "offset"})
    if (fault.params.count(nonneg) && fault.params.at(nonneg) < 0.0)
      return std::string("params.") + nonneg + ": must be >= 0";
  if (fault.params.count("x") != fault.params.count("y"))
    return "params: x and y go together";
  if (!std::isfinite(fault.duration) || fault.duration < 0.0)
    return "duration: must be a number >= 0 (s)";
  if (fault.trigger == FaultTrigger::AT_STEP && fault.at_step < 1)
    return "step: must be >= 1 (sim steps are counted from 1)";
  if (fault.trigger == FaultTrigger::AT_BEHAVIOUR_STEP && fault.at_step < 1)
    return "behaviour_step: must be >= 1 (behaviour steps are counted from 1)";
  if (fault.trigger == FaultTrigger::AFTER_TIME && (!std::isfinite(fault.after) || fault.after < 0))
    return "after: must be a number >= 0 (s)";
  if (fault.trigger == FaultTrigger::NEXT_BEHAVIOUR && fault.behaviour == BehaviourKind::NONE)
    return "behaviour: NEXT_BEHAVIOUR needs one of goto, align, manipulate, brace, reposition";
  if (model && !fault.target.empty())
  {
    bool found = false;
    for (int i = 0; i < model->size() && !found; ++i)
      found = model->component(i).id == fault.target;
    if (!found)
      return "target: no component '" + fault.target + "' in the goal";
  }
  return "";
}

asm_lcm::fault_command_t toLcm(const FaultCommand& command, int request_id, int64_t utime)
{
  asm_lcm::fault_command_t m;
  const Fault& f = command.fault;
  m.utime = utime;
  m.request_id = request_id;
  m.type = command.clear_estop ? CLEAR_ESTOP : faultTypeName(f.type);
  m.target = f.target;
  m.trigger = triggerName(f.trigger);
  m.behaviour = f.trigger == FaultTrigger::NEXT_BEHAVIOUR ? behaviourName(f.behaviour) : "";
  m.at_step = f.at_step;
  m.after = f.after;
  m.duration = f.duration;
  for (const auto& [name, value] : f.params)
  {
    m.param_names.push_back(name);
    m.param_values.push_back(value);
  }
  m.num_params = static_cast<int32_t>(m.param_names.size());
  return m;
}

bool fromLcm(const asm_lcm::fault_command_t& m, FaultCommand& command, std::string& error)
{
  command = FaultCommand();
  if (m.type == CLEAR_ESTOP)
  {
    command.clear_estop = true;
    return true;
  }
  Fault& f = command.fault;
  if (!faultTypeFromName(m.type, f.type))
  {
    error = "type: unknown fault type '" + m.type + "'";
    return false;
  }
  f.target = m.target;
  if (m.trigger.empty())
    f.trigger = FaultTrigger::NOW;
  else if (!triggerFromName(m.trigger, f.trigger))
  {
    error = "trigger: unknown trigger '" + m.trigger +
            "' (NOW, AT_STEP, AT_BEHAVIOUR_STEP, NEXT_BEHAVIOUR, AFTER_TIME)";
    return false;
  }
  if (f.trigger == FaultTrigger::NEXT_BEHAVIOUR && !behaviourFromName(m.behaviour, f.behaviour))
  {
    error = "behaviour: unknown behaviour '" + m.behaviour +
            "' (goto, align, manipulate, brace, reposition)";
    return false;
  }
  f.at_step = static_cast<long>(m.at_step);
  f.after = m.after;
  f.duration = m.duration;
  if (m.param_names.size() != m.param_values.size())
  {
    error = "params: " + std::to_string(m.param_names.size()) + " names but " +
            std::to_string(m.param_values.size()) + " values";
    return false;
  }
  for (size_t i = 0; i < m.param_names.size(); ++i)
    f.params[m.param_names[i]] = m.param_values[i];
  const std::string problem = checkFault(f);
  if (!problem.empty())
  {
    error = problem;
    return false;
  }
  return true;
}

asm_lcm::fault_record_t toLcm(const FaultRecord& record, int request_id)
{
  asm_lcm::fault_record_t m;
  m.id = record.id;
  m.request_id = request_id;
  m.type = faultTypeName(record.fault.type);
  m.target = record.fault.target;
  m.trigger = triggerName(record.fault.trigger);
  if (record.fault.trigger == FaultTrigger::NEXT_BEHAVIOUR)
    m.trigger += std::string(":") + behaviourName(record.fault.behaviour);
  else if (record.fault.trigger == FaultTrigger::AT_STEP ||
           record.fault.trigger == FaultTrigger::AT_BEHAVIOUR_STEP)
    m.trigger += ":" + std::to_string(record.fault.at_step);
  else if (record.fault.trigger == FaultTrigger::AFTER_TIME)
    m.trigger += ":" + number(record.fault.after);
  m.injected = record.injected;
  m.fired = record.fired;
  m.applied = record.applied;
  m.expired = record.expired;
  m.fire_time = record.fire_time;
  m.effect = record.effect;
  return m;
}

}  // namespace asm_sim
