/// @file fault_schedule.cpp
/// Fault schedule YAML files and inject_fault's command line.
#include "asm_sim/fault_schedule.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace asm_sim
{
namespace
{
/// A schedule problem, thrown while reading and turned into the error text.
struct ScheduleError
{
  std::string field;
  std::string problem;
};

double number(const YAML::Node& node, const std::string& field)
{
  try
  {
    const double x = node.as<double>();
    if (!std::isfinite(x))
      throw ScheduleError{field, "not a finite number"};
    return x;
  }
  catch (const YAML::Exception&)
  {
    throw ScheduleError{field, "expected a number"};
  }
}

std::string text(const YAML::Node& node, const std::string& field)
{
  if (!node.IsScalar())
    throw ScheduleError{field, "expected a string"};
  return node.as<std::string>();
}

/// Parses "NAME" as a command type: a FaultType name or CLEAR_ESTOP.
void setType(const std::string& name, FaultCommand& command, const std::string& field)
{
  if (name == CLEAR_ESTOP)
  {
    command.clear_estop = true;
    return;
  }
  if (!faultTypeFromName(name, command.fault.type))
    throw ScheduleError{field, "unknown fault type '" + name +
                                   "' (TRANSIENT_OBSTACLE, PERMANENT_OBSTACLE, WHEEL_STALL, "
                                   "MARKERS_OCCLUDED, GRASP_FAILURE, DROP_IN_TRANSIT, "
                                   "MISALIGNED_PLACEMENT, BRACE_FAILURE, ESTOP, CLEAR_ESTOP)"};
}

void setNext(const std::string& name, Fault& fault, const std::string& field)
{
  if (!behaviourFromName(name, fault.behaviour))
    throw ScheduleError{
        field, "unknown behaviour '" + name + "' (goto, align, manipulate, brace, reposition)"};
  fault.trigger = FaultTrigger::NEXT_BEHAVIOUR;
}

FaultCommand readEntry(const YAML::Node& entry, const std::string& where)
{
  if (!entry.IsMap())
    throw ScheduleError{where, "expected a map with at least 'type'"};
  FaultCommand command;
  Fault& f = command.fault;
  int triggers = 0;
  bool has_type = false;
  for (const auto& kv : entry)
  {
    const std::string key = kv.first.as<std::string>();
    const std::string field = where + "." + key;
    const YAML::Node& v = kv.second;
    if (key == "type")
    {
      setType(text(v, field), command, field);
      has_type = true;
    }
    else if (key == "target")
      f.target = text(v, field);
    else if (key == "step" || key == "behaviour_step")
    {
      const double s = number(v, field);
      if (s < 1 || s != std::floor(s))
        throw ScheduleError{field, "must be an integer >= 1"};
      f.trigger = key == "step" ? FaultTrigger::AT_STEP : FaultTrigger::AT_BEHAVIOUR_STEP;
      f.at_step = static_cast<long>(s);
      ++triggers;
    }
    else if (key == "next")
    {
      setNext(text(v, field), f, field);
      ++triggers;
    }
    else if (key == "after")
    {
      f.after = number(v, field);
      if (f.after < 0)
        throw ScheduleError{field, "must be >= 0 (s)"};
      f.trigger = FaultTrigger::AFTER_TIME;
      ++triggers;
    }
    else if (key == "duration")
      f.duration = number(v, field);
    else if (key == "delay")
    {
      command.delay = number(v, field);
      if (command.delay < 0)
        throw ScheduleError{field, "must be >= 0 (s)"};
    }
    else if (key == "params")
    {
      if (!v.IsMap())
        throw ScheduleError{field, "expected a map of name: number"};
      for (const auto& p : v)
      {
        const std::string name = p.first.as<std::string>();
        f.params[name] = number(p.second, field + "." + name);
      }
    }
    else
      throw ScheduleError{field,
                          "unknown key (type, target, step, behaviour_step, next, after, duration, "
                          "params, delay)"};
  }
  if (!has_type)
    throw ScheduleError{where + ".type", "missing"};
  if (triggers > 1)
    throw ScheduleError{where, "give at most one of step, behaviour_step, next, after (none: now)"};
  if (!command.clear_estop)
  {
    const std::string problem = checkFault(f);
    if (!problem.empty())
      throw ScheduleError{where + "." + problem.substr(0, problem.find(':')),
                          problem.substr(problem.find(':') + 2)};
  }
  return command;
}

bool parseNumber(const std::string& s, double& x)
{
  try
  {
    size_t used = 0;
    x = std::stod(s, &used);
    return used == s.size() && std::isfinite(x);
  }
  catch (const std::exception&)
  {
    return false;
  }
}
}  // namespace

bool parseFaultSchedule(const std::string& yaml_text, const std::string& source_name,
                        std::vector<FaultCommand>& commands, std::string& error)
{
  commands.clear();
  YAML::Node root;
  try
  {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::Exception& e)
  {
    error = source_name + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " +
            e.msg;
    return false;
  }
  try
  {
    if (!root.IsMap())
      throw ScheduleError{"", "expected a map with the key 'faults' (a list)"};
    for (const auto& kv : root)
      if (kv.first.as<std::string>() != "faults")
        throw ScheduleError{kv.first.as<std::string>(), "unknown key (only 'faults')"};
    const YAML::Node list = root["faults"];
    if (!list || !list.IsSequence())
      throw ScheduleError{"faults", "missing or not a list"};
    for (size_t i = 0; i < list.size(); ++i)
      commands.push_back(readEntry(list[i], "faults[" + std::to_string(i) + "]"));
  }
  catch (const ScheduleError& e)
  {
    error = source_name + ": " + (e.field.empty() ? "" : e.field + ": ") + e.problem;
    return false;
  }
  catch (const YAML::Exception& e)
  {
    error = source_name + ": " + e.what();
    return false;
  }
  return true;
}

bool parseFaultScheduleFile(const std::string& path, std::vector<FaultCommand>& commands,
                            std::string& error)
{
  std::ifstream in(path);
  if (!in)
  {
    error = path + ": cannot read the fault schedule file";
    return false;
  }
  std::stringstream s;
  s << in.rdbuf();
  return parseFaultSchedule(s.str(), path, commands, error);
}

std::string injectUsage()
{
  return "usage: inject_fault [TYPE] [--target C]\n"
         "                    [--step N | --behaviour-step N | --next BEHAVIOUR | --after T]\n"
         "                    [--duration S] [--param k=v ...] [--schedule FILE.yaml]\n"
         "                    [--url URL] [--channel ASM_...] [--wait-status] [--timeout S]\n"
         "  TYPE: TRANSIENT_OBSTACLE PERMANENT_OBSTACLE WHEEL_STALL MARKERS_OCCLUDED\n"
         "        GRASP_FAILURE DROP_IN_TRANSIT MISALIGNED_PLACEMENT BRACE_FAILURE ESTOP\n"
         "        CLEAR_ESTOP\n"
         "  Sends the fault (then every entry of the schedule) on LCM channel ASM_FAULT (or\n"
         "  --channel); --wait-status waits for sim_node's answer on CHANNEL_STATUS (exit 1 if\n"
         "  rejected or unanswered).\n"
         "  Default URL " +
         std::string(DEFAULT_LCM_URL) + ". Bad arguments: exit 2.\n";
}

bool parseInjectArgs(const std::vector<std::string>& args, InjectOptions& options,
                     std::string& error)
{
  options = InjectOptions();
  FaultCommand command;
  bool have_type = false, have_fault_option = false;
  int triggers = 0;
  std::string schedule;
  for (size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto value = [&](std::string& out) -> bool
    {
      if (i + 1 >= args.size())
      {
        error = a + ": needs a value";
        return false;
      }
      out = args[++i];
      return true;
    };
    auto numberArg = [&](double& out) -> bool
    {
      std::string v;
      if (!value(v))
        return false;
      if (!parseNumber(v, out))
      {
        error = a + ": '" + v + "' is not a number";
        return false;
      }
      return true;
    };
    std::string v;
    double x = 0.0;
    if (a == "-h" || a == "--help")
      options.help = true;
    else if (a == "--url")
    {
      if (!value(options.url))
        return false;
    }
    else if (a == "--channel")
    {
      if (!value(options.channel))
        return false;
      if (options.channel.rfind("ASM_", 0) != 0)
      {
        error = "--channel: '" + options.channel + "' does not start with ASM_";
        return false;
      }
    }
    else if (a == "--wait-status")
      options.wait_status = true;
    else if (a == "--timeout")
    {
      if (!numberArg(options.timeout))
        return false;
      if (options.timeout <= 0)
      {
        error = "--timeout: must be > 0";
        return false;
      }
    }
    else if (a == "--schedule")
    {
      if (!value(schedule))
        return false;
    }
    else if (a == "--target")
    {
      if (!value(command.fault.target))
        return false;
      have_fault_option = true;
    }
    else if (a == "--step" || a == "--behaviour-step")
    {
      if (!numberArg(x))
        return false;
      if (x < 1 || x != std::floor(x))
      {
        error = a + ": must be an integer >= 1";
        return false;
      }
      command.fault.trigger =
          a == "--step" ? FaultTrigger::AT_STEP : FaultTrigger::AT_BEHAVIOUR_STEP;
      command.fault.at_step = static_cast<long>(x);
      have_fault_option = true;
      ++triggers;
    }
    else if (a == "--next")
    {
      if (!value(v))
        return false;
      if (!behaviourFromName(v, command.fault.behaviour))
      {
        error =
            "--next: unknown behaviour '" + v + "' (goto, align, manipulate, brace, reposition)";
        return false;
      }
      command.fault.trigger = FaultTrigger::NEXT_BEHAVIOUR;
      have_fault_option = true;
      ++triggers;
    }
    else if (a == "--after")
    {
      if (!numberArg(command.fault.after))
        return false;
      command.fault.trigger = FaultTrigger::AFTER_TIME;
      have_fault_option = true;
      ++triggers;
    }
    else if (a == "--duration")
    {
      if (!numberArg(command.fault.duration))
        return false;
      have_fault_option = true;
    }
    else if (a == "--param")
    {
      bool any = false;
      while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0 &&
             args[i + 1].find('=') != std::string::npos)
      {
        const std::string kv = args[++i];
        const size_t eq = kv.find('=');
        if (!parseNumber(kv.substr(eq + 1), x) || eq == 0)
        {
          error = "--param: '" + kv + "' is not name=number";
          return false;
        }
        command.fault.params[kv.substr(0, eq)] = x;
        any = true;
      }
      if (!any)
      {
        error = "--param: needs name=number (e.g. --param distance=1.0)";
        return false;
      }
      have_fault_option = true;
    }
    else if (a.rfind("-", 0) == 0)
    {
      error = a + ": unknown option";
      return false;
    }
    else if (have_type)
    {
      error = a + ": a second fault type (one TYPE per call; use --schedule for more)";
      return false;
    }
    else
    {
      if (a == CLEAR_ESTOP)
        command.clear_estop = true;
      else if (!faultTypeFromName(a, command.fault.type))
      {
        error = "TYPE: unknown fault type '" + a + "'";
        return false;
      }
      have_type = true;
    }
  }
  if (options.help)
    return true;
  if (triggers > 1)
  {
    error = "--step, --behaviour-step, --next, --after: give at most one";
    return false;
  }
  if (have_fault_option && !have_type)
  {
    error = "TYPE: fault options given without a fault type";
    return false;
  }
  if (have_type)
  {
    if (!command.clear_estop)
    {
      const std::string problem = checkFault(command.fault);
      if (!problem.empty())
      {
        error = std::string(faultTypeName(command.fault.type)) + ": " + problem;
        return false;
      }
    }
    options.commands.push_back(command);
  }
  if (!schedule.empty())
  {
    std::vector<FaultCommand> more;
    if (!parseFaultScheduleFile(schedule, more, error))
      return false;
    options.commands.insert(options.commands.end(), more.begin(), more.end());
  }
  if (options.commands.empty())
  {
    error = "nothing to send: give a TYPE or --schedule FILE";
    return false;
  }
  return true;
}

}  // namespace asm_sim
