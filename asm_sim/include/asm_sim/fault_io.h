/// @file fault_io.h
/// The LCM fault channel without the transport: names of fault fields, validation of a fault
/// against a goal, and the conversions asm_sim::Fault <-> asm_lcm::fault_command_t and
/// FaultRecord -> asm_lcm::fault_record_t. ROS-free; the generated LCM types are header-only.
#pragma once

#include <string>
#include <vector>

#include "asm_lcm/fault_command_t.hpp"
#include "asm_lcm/fault_record_t.hpp"
#include "asm_lcm/fault_status_t.hpp"
#include "asm_planner/assembly_model.h"
#include "asm_sim/fault.h"

namespace asm_sim
{
/// Channel of fault commands (asm_lcm::fault_command_t).
constexpr const char* FAULT_CHANNEL = "ASM_FAULT";
/// Channel of the simulator's answers and fault reports (asm_lcm::fault_status_t).
constexpr const char* FAULT_STATUS_CHANNEL = "ASM_FAULT_STATUS";
/// Default LCM URL: multicast that never leaves this host.
constexpr const char* DEFAULT_LCM_URL = "udpm://239.255.76.67:7667?ttl=0";
/// The command type that ends an emergency stop (not a FaultType).
constexpr const char* CLEAR_ESTOP = "CLEAR_ESTOP";

/// One command of the fault channel: inject `fault`, or (clear_estop) end the emergency stop.
struct FaultCommand
{
  bool clear_estop = false;
  Fault fault;
  /// Schedules only: wall-clock seconds inject_fault waits before sending this command.
  double delay = 0.0;
};

/// Upper-case name of a trigger ("NOW", "AT_STEP", "NEXT_BEHAVIOUR", "AFTER_TIME").
const char* triggerName(FaultTrigger trigger);
/// Inverse of triggerName() (false: unknown).
bool triggerFromName(const std::string& name, FaultTrigger& trigger);
/// A behaviour kind from its name in any case ("goto", "Goto", "GOTO"); NONE is refused.
bool behaviourFromName(const std::string& name, BehaviourKind& kind);
/// The parameter names a fault type understands (README, "Faults").
std::vector<std::string> faultParamNames(FaultType type);

/// Checks a fault: parameters known to its type and finite, non-negative times, a positive
/// step for AT_STEP, and (with `model`) a target that names a component. Returns "" when the
/// fault is valid, else the problem, naming the field.
std::string checkFault(const Fault& fault, const asm_planner::AssemblyModel* model = nullptr);

/// The LCM message of a command (`request_id` is echoed by the simulator's answer).
asm_lcm::fault_command_t toLcm(const FaultCommand& command, int request_id, int64_t utime = 0);
/// A command from its LCM message; false with `error` (naming the field) when it is malformed.
/// Validation against a goal is checkFault()'s job.
bool fromLcm(const asm_lcm::fault_command_t& message, FaultCommand& command, std::string& error);
/// The LCM record of an injected fault.
asm_lcm::fault_record_t toLcm(const FaultRecord& record, int request_id);

}  // namespace asm_sim
