/// @file fault_schedule.h
/// Fault schedules (YAML files of fault commands, for repeatable campaigns) and the command line
/// of inject_fault. ROS-free and transport-free, so both are unit-tested.
#pragma once

#include <string>
#include <vector>

#include "asm_sim/fault_io.h"

namespace asm_sim
{
/// Reads a fault schedule file (schema in asm_sim/README.md). False with `error` as
/// `FILE: faults[i].FIELD: problem` on the first problem; `commands` is then unspecified.
bool parseFaultScheduleFile(const std::string& path, std::vector<FaultCommand>& commands,
                            std::string& error);
/// The same for YAML text; `source_name` stands for the file name in messages.
bool parseFaultSchedule(const std::string& yaml_text, const std::string& source_name,
                        std::vector<FaultCommand>& commands, std::string& error);

/// What inject_fault was asked to do.
struct InjectOptions
{
  std::vector<FaultCommand> commands;  ///< in sending order
  std::string url = DEFAULT_LCM_URL;
  std::string channel = FAULT_CHANNEL;  ///< answers come on channel + "_STATUS"
  bool wait_status = false;             ///< wait for the simulator's answer to every command
  double timeout = 5.0;                 ///< s to wait for each answer (--timeout)
  bool help = false;
};

/// Usage text of inject_fault.
std::string injectUsage();
/// Parses inject_fault's arguments (without the program name). False with `error` naming the
/// argument (or the schedule file and field) on the first problem.
bool parseInjectArgs(const std::vector<std::string>& args, InjectOptions& options,
                     std::string& error);

}  // namespace asm_sim
