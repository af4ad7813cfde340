/// @file fault.h
/// Faults injected into the simulated world (later from LCM). Each one changes the world so that
/// the robot shows the failure the real one would (README, "Faults").
#pragma once

#include <map>
#include <string>

#include "asm_sim/sim_types.h"

namespace asm_sim
{
/// What goes wrong.
enum class FaultType
{
  TRANSIENT_OBSTACLE,    ///< a box appears on the path and goes away after `duration`
  PERMANENT_OBSTACLE,    ///< a box appears on the path and stays
  WHEEL_STALL,           ///< the wheels stop turning (for `duration`; 0: for good)
  MARKERS_OCCLUDED,      ///< plates appear in front of markers (for `duration`; 0: for good)
  GRASP_FAILURE,         ///< the next grasp slips: the component is nudged in its slot
  DROP_IN_TRANSIT,       ///< the carried component falls to the floor
  MISALIGNED_PLACEMENT,  ///< the next placement is offset by (dx, dy, dyaw)
  BRACE_FAILURE,         ///< the crane refuses to brace / reposition
  ESTOP,                 ///< everything stops (for `duration`; 0: until clearEstop())
};

/// Upper-case name of a fault type; faultTypeFromName() is its inverse (false: unknown).
const char* faultTypeName(FaultType type);
bool faultTypeFromName(const std::string& name, FaultType& type);

/// When a fault fires.
enum class FaultTrigger
{
  NOW,             ///< at the next step
  NEXT_BEHAVIOUR,  ///< when the next behaviour of kind `behaviour` starts
  AT_STEP,         ///< at the step(dt) call number `at_step` (counted from 1)
  AFTER_TIME,      ///< `after` simulated seconds after injection
  /// At the `at_step`-th step during which a behaviour runs (counted from 1): unlike AT_STEP it
  /// does not depend on how long the simulator idled between behaviours (startup, planning,
  /// the executive's reaction), so the same goals and seed meet it at the same moment.
  AT_BEHAVIOUR_STEP,
};

/// One fault.
struct Fault
{
  FaultType type = FaultType::ESTOP;
  /// Component id it applies to ("": whatever the behaviour handles; obstacles: ignored).
  std::string target;
  FaultTrigger trigger = FaultTrigger::NOW;
  BehaviourKind behaviour = BehaviourKind::GOTO;  ///< NEXT_BEHAVIOUR
  long at_step = 0;                               ///< AT_STEP, AT_BEHAVIOUR_STEP
  double after = 0.0;                             ///< AFTER_TIME (s)
  double duration = 0.0;                          ///< s the effect lasts (0: type default, README)
  /// Type parameters (README): obstacles "distance", "size", "height", "x", "y";
  /// DROP_IN_TRANSIT "delay"; MISALIGNED_PLACEMENT "dx", "dy", "dyaw";
  /// GRASP_FAILURE "offset".
  std::map<std::string, double> params;
};

/// What happened to an injected fault.
struct FaultRecord
{
  int id = 0;
  Fault fault;
  double injected = 0.0;  ///< simulated time of injection
  bool fired = false;
  /// An obstacle fault to place on the path ahead whose trigger came while no Goto ran: it
  /// fires when the next one starts.
  bool armed = false;
  bool applied = false;  ///< its effect changed the world
  bool expired = false;  ///< its effect is over (or it was consumed)
  double fire_time = 0.0;
  std::string effect;  ///< what it changed, readable
};

}  // namespace asm_sim
