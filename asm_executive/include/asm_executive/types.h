/// @file types.h
/// The executive's own plain-data view of a plan: what one assembly step and one setup task
/// carry. It mirrors the planner's plan files field for field but never includes planner code:
/// the executive receives plans through messages (later asm_msgs) and converts them to these.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace asm_executive
{
/// A planar pose (world frame unless stated otherwise).
struct Pose2D
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// Outcome codes of planner answers. The numbers are those of asm_planner::StatusCode (and, later,
/// of the asm_msgs constants); they must never change.
enum class OutcomeCode
{
  SUCCESS = 0,
  INFEASIBLE = 1,
  INVALID_GOAL = 2,
  NO_REPAIR = 3,
  IMPASSABLE = 4,
  UNKNOWN_PLAN = 5,
  INVALID_REQUEST = 6,
  TIMEOUT = 7,
};

/// Upper-case name of an outcome code ("SUCCESS", "NO_REPAIR", ...).
const char* outcomeName(OutcomeCode code);

/// Crane parameters of BraceStructure or RepositionStructure.
struct CraneParams
{
  bool needed = false;  ///< false: the sub-task succeeds at once
  int component = -1;   ///< the component the crane holds (the hanging beam)
  std::string component_id;
  Pose2D hook;                ///< where the hook holds it (world)
  double dx = 0.0, dy = 0.0;  ///< RepositionStructure: translation of the braced structure (m)
};

/// One plan step (one AssembleComponent): everything its four sub-tasks need.
struct StepParams
{
  int component = -1;                 ///< component index (the planner's numbering)
  std::string component_id;           ///< component name, e.g. "bx0_0"
  int approach = 0;                   ///< index of the approach pose used to install
  std::vector<int> source;            ///< installed components before the step (the edge's source)
  Pose2D storage;                     ///< the component's storage slot (world): where it is grasped
  std::vector<Pose2D> retrieve_path;  ///< Goto waypoints to the pick pose (world)
  std::vector<Pose2D> install_path;   ///< Goto waypoints, carrying, to the approach pose (world)
  /// The carrying drive as planned before the first repair made while carrying: a repaired
  /// drive begins where the robot stopped, so backing out (ReplanQuery::retrace) follows this
  /// one. Empty until such a repair.
  std::vector<Pose2D> carried_along;
  std::vector<int> retrieve_markers;  ///< marker ids Align must see at the storage slot
  std::vector<int> install_markers;   ///< marker ids Align must see at the approach pose
  std::array<double, 4> install_pose{{0.0, 0.0, 0.0, 0.0}};  ///< x, y, z, yaw (`structure` frame)
  std::vector<std::string> connections;  ///< installed components the new one connects to
  CraneParams brace;                     ///< BraceStructure
  CraneParams reposition;                ///< RepositionStructure
  double cost = 0.0;
};

/// Kinds of setup task (run before a re-planned sequence to return to a clean state).
enum class SetupKind
{
  RETURN_COMPONENT,  ///< drive the carried component back along `path` and put it down at `slot`
  RELEASE_BRACE,     ///< the crane lets go of the braced component
};

/// "ReturnComponent" / "ReleaseBrace".
const char* setupKindName(SetupKind kind);
/// Parses a setupKindName; false when unknown.
bool parseSetupKind(const std::string& name, SetupKind& kind);

/// One setup task of a re-plan answer.
struct SetupTaskParams
{
  SetupKind kind = SetupKind::RETURN_COMPONENT;
  int component = -1;  ///< the carried / braced component
  std::string component_id;
  std::vector<Pose2D> path;  ///< RETURN_COMPONENT: Goto waypoints to the pick pose of its slot
  Pose2D slot;               ///< RETURN_COMPONENT: where it is put down
  double cost = 0.0;
};

/// A plan as the executive runs it.
struct PlanData
{
  std::vector<int> initial;            ///< installed components before the first step
  std::vector<SetupTaskParams> setup;  ///< run before the first step (re-plans)
  std::vector<StepParams> steps;       ///< one AssembleComponent each, in order
};

/// One-line summary of a step ("c3 (index 3), approach 1, 2+3 waypoints, brace").
std::string describeStep(const StepParams& step);
/// One-line summary of a setup task.
std::string describeSetupTask(const SetupTaskParams& task);

}  // namespace asm_executive
