/// @file ros_conversions.h
/// Conversions between asm_msgs and asm_executive_core's plain data: plans and steps (component
/// ids <-> indices), failures, outcome codes, recovery counters and task-tree snapshots.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <asm_msgs/AssemblyPlan.h>
#include <asm_msgs/FailureReport.h>
#include <asm_msgs/Obstacle.h>
#include <asm_msgs/RecoveryCounts.h>
#include <asm_msgs/TaskTree.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Pose2D.h>

#include "asm_executive/failure.h"
#include "asm_executive/snapshot.h"
#include "asm_executive/types.h"
#include "asm_executive/world_state.h"

namespace asm_executive
{
/// Component ids <-> indices (and pick poses), learned from the planner's plans and components.
class ComponentMap
{
 public:
  /// Records that component `index` is called `id`.
  void add(int index, const std::string& id);
  /// Records where the robot base stands to grasp component `index`.
  void setPick(int index, const Pose2D& pick);
  /// Learns every step's and setup task's component of `plan`.
  void learn(const asm_msgs::AssemblyPlan& plan);
  /// The index of `id`, or -1 when unknown ("" gives -1 too).
  int index(const std::string& id) const;
  /// The id of `index`; "" for -1, "#N" when unknown.
  std::string id(int index) const;
  /// Indices of `ids` (unknown ids are skipped; `unknown` receives them when given).
  std::vector<int> indices(const std::vector<std::string>& ids,
                           std::vector<std::string>* unknown = nullptr) const;
  /// Ids of `indices`.
  std::vector<std::string> ids(const std::vector<int>& indices) const;
  /// Pick pose of `index`; false when unknown.
  bool pick(int index, Pose2D& pose) const;
  /// Number of known components.
  std::size_t size() const { return by_index_.size(); }

 private:
  std::map<std::string, int> by_id_;
  std::map<int, std::string> by_index_;
  std::map<int, Pose2D> picks_;
};

/// Planar pose of a geometry_msgs/Pose (yaw about +z; an all-zero quaternion is yaw 0).
Pose2D fromPose(const geometry_msgs::Pose& pose);
/// geometry_msgs/Pose of a planar pose (z = 0).
geometry_msgs::Pose toPose(const Pose2D& pose);
/// geometry_msgs/Pose2D of a planar pose.
geometry_msgs::Pose2D toPose2D(const Pose2D& pose);
/// Planar pose of a geometry_msgs/Pose2D.
Pose2D fromPose2D(const geometry_msgs::Pose2D& pose);

/// The executive's step of a plan step. Empty drives (proxy cost model) become one waypoint:
/// the pick pose (or the storage slot) for retrieve, the approach pose for install. Retrieve
/// markers follow the planner's convention: 4 * index + 0..3.
StepParams fromStep(const asm_msgs::AssemblyStep& step, const ComponentMap& components);
/// The executive's setup task (an empty path becomes the pick pose or the slot).
SetupTaskParams fromSetupTask(const asm_msgs::SetupTask& task, const ComponentMap& components);
/// The executive's plan (initial ids mapped to indices).
PlanData fromPlan(const asm_msgs::AssemblyPlan& plan, const ComponentMap& components);

/// The observed obstacle as a message.
asm_msgs::Obstacle toObstacle(const Obstacle& obstacle);
/// An obstacle message as the core's obstacle.
Obstacle fromObstacle(const asm_msgs::Obstacle& obstacle);
/// The planner's failure report of `failure` (progress: the failed behaviour's, clamped to 0..1).
asm_msgs::FailureReport toFailureReport(const Failure& failure);

/// The failure type of an asm_msgs/BehaviourOutcome code; false for SUCCESS and unknown codes.
bool failureFromBehaviourCode(int code, FailureType& type);
/// The core's outcome code of an asm_msgs/Outcome code (unknown codes: INVALID_REQUEST).
OutcomeCode outcomeFromCode(int code);

/// The counters as a message.
asm_msgs::RecoveryCounts toRecoveryCounts(const RecoveryCounters& counters);
/// The snapshot and the world state as a TaskTree message (header left to the caller).
asm_msgs::TaskTree toTaskTree(const std::vector<NodeSnapshot>& nodes, const WorldState& world,
                              const ComponentMap& components);

}  // namespace asm_executive
