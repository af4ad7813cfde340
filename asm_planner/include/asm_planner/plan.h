/// @file plan.h
/// An assembly plan: one AssembleComponent step per component, with the parameters the
/// executive needs, and its text / YAML forms.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/outcome.h"

namespace asm_planner
{
/// Crane parameters of a step (BraceStructure / RepositionStructure).
struct CraneStep
{
  bool needed = false;
  int component = -1;         ///< the component the crane holds (the hanging beam)
  Pose2D hook;                ///< where the hook holds it (world)
  double dx = 0.0, dy = 0.0;  ///< RepositionStructure: translation of the braced structure (m)
};

/// One AssembleComponent step: RetrieveComponent, BraceStructure, RepositionStructure,
/// InstallComponent, each made of Goto / Align / Manipulate with these parameters.
struct PlanStep
{
  int component = -1;
  std::string component_id;
  int approach = 0;         ///< index of the approach pose used to install
  int from_position = -1;   ///< START_POSITION or component * K + approach before the step
  Pose2D robot_from;        ///< where the robot stands when the step starts (world)
  Pose2D storage;           ///< the component's storage slot (world)
  Pose2D approach_pose;     ///< where the robot stands to install (world)
  std::vector<int> source;  ///< installed components before the step (ascending indices)
  std::vector<int> target;  ///< after the step
  double cost = 0.0;
  double drive_to_storage = 0.0;
  double drive_to_install = 0.0;
  double manipulation = 0.0;
  double clearance = 0.0;             ///< smallest clearance along the drives (0: unknown)
  std::vector<Pose2D> retrieve_path;  ///< Goto waypoints to the pick pose (world)
  std::vector<Pose2D> install_path;   ///< Goto waypoints, carrying, to the approach pose
  CraneStep brace;
  CraneStep reposition;
  std::vector<int> align_markers;        ///< marker ids Align must see (see README, "Markers")
  std::vector<std::string> connections;  ///< installed components the new one connects to
  std::array<double, 4> install_pose{{0, 0, 0, 0}};  ///< x, y, z, yaw in the `structure` frame
};

/// A setup task that returns the robots to a clean state before a re-planned sequence.
struct SetupTask
{
  std::string type;    ///< "ReturnComponent" (drive it back to its slot) or "ReleaseBrace"
  int component = -1;  ///< the carried / braced component
  std::string component_id;
  std::vector<Pose2D> path;  ///< ReturnComponent: Goto waypoints to the pick pose
  Pose2D slot;               ///< ReturnComponent: where it is put down
  double cost = 0.0;
};

/// A whole plan.
struct Plan
{
  std::string goal_name;
  std::string graph;   ///< "base" or "extended"
  std::string search;  ///< search mode that produced it
  std::string cost_model;
  unsigned seed = 0;
  std::vector<int> initial;      ///< installed components before the first step
  std::vector<SetupTask> setup;  ///< re-plans: run these before the first step
  std::vector<PlanStep> steps;
  double cost = 0.0;
  /// Plan files only: the evaluations file of the search that made the plan (`plan
  /// --evaluations-out`), relative to the plan file's folder unless absolute; "" for none.
  std::string evaluations;
};

/// Visual markers: component c carries MARKERS_PER_COMPONENT markers with ids
/// c * MARKERS_PER_COMPONENT + 0 .. 3 (one on each side).
constexpr int MARKERS_PER_COMPONENT = 4;

/// Fills the parameters that follow from the model and the step's source state alone:
/// connections (installed neighbours), Align markers (the component's and its connections'),
/// the install pose in the `structure` frame, storage slot and approach pose.
void fillStepParameters(PlanStep& step, const AssemblyModel& model);

/// Readable multi-line description of a plan.
std::string planToText(const Plan& plan, const AssemblyModel& model);
/// YAML form of a plan (what `plan --out` writes; see README, "Plan files").
std::string planToYaml(const Plan& plan, const AssemblyModel& model);
/// Reads a plan file written by planToYaml for `model`. INVALID_REQUEST naming the file, the
/// field and the problem when it is malformed or names components the model does not have.
Outcome readPlanYaml(const std::string& path, const AssemblyModel& model, Plan& plan);

}  // namespace asm_planner
