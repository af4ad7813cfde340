/// @file planner_ros.h
/// Conversions between asm_planner_core types and asm_msgs / geometry_msgs, and the planner
/// node's rviz markers and static frames. Only planner_node links this (the core stays ROS-free).
#pragma once

#include <string>
#include <vector>

#include <asm_msgs/AssemblyPlan.h>
#include <asm_msgs/Component.h>
#include <asm_msgs/GraphCounts.h>
#include <asm_msgs/ImpassableEdge.h>
#include <asm_msgs/Obstacle.h>
#include <asm_msgs/Outcome.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "asm_planner/assembly_model.h"
#include "asm_planner/graph_counter.h"
#include "asm_planner/outcome.h"
#include "asm_planner/plan.h"
#include "asm_planner/search.h"

namespace asm_planner
{
namespace node
{
/// The fixed frame of every pose the node sends or receives.
constexpr const char* WORLD_FRAME = "world";
/// The goal structure's frame (its `placement` in `world`).
constexpr const char* STRUCTURE_FRAME = "structure";
/// The storage area's frame: origin at the area's min corner, axes parallel to `world`.
constexpr const char* STORAGE_FRAME = "storage";

/// A planar pose as a geometry_msgs/Pose (z = `z`, rotation by yaw about +z).
geometry_msgs::Pose toPoseMsg(const Pose2D& pose, double z = 0.0);
/// Every pose of a path.
std::vector<geometry_msgs::Pose> toPoseMsgs(const std::vector<Pose2D>& path);
/// The planar part of a pose (x, y, yaw about z). False with `error` set when a value is not
/// finite. An all-zero quaternion (the message default) counts as yaw 0.
bool fromPoseMsg(const geometry_msgs::Pose& msg, Pose2D& pose, std::string& error);

/// A typed outcome as a message (code, its name, message).
asm_msgs::Outcome toOutcomeMsg(const Outcome& outcome);
/// A component with its geometry, storage slot, pick and approach poses.
asm_msgs::Component toComponentMsg(const AssemblyModel& model, int index);
/// A setup task as a message.
asm_msgs::SetupTask toSetupTaskMsg(const SetupTask& task);
/// A core plan as a message: everything but header.stamp, plan_id, parent_id and statistics.
asm_msgs::AssemblyPlan toPlanMsg(const Plan& plan, const AssemblyModel& model);
/// Search work as plan statistics (edges_evaluated / edges_reused are the caller's).
asm_msgs::PlanStatistics toStatisticsMsg(const SearchStats& stats);
/// Graph figures as a message.
asm_msgs::GraphCounts toCountsMsg(const GraphCounts& counts);

/// Component ids to ascending indices. False with `error` naming `what` and the id when one is
/// unknown or repeated.
bool idsToIndices(const std::vector<std::string>& ids, const AssemblyModel& model,
                  const std::string& what, std::vector<int>& indices, std::string& error);
/// One component id ("" gives -1) to its index. False with `error` when it is unknown.
bool idToIndex(const std::string& id, const AssemblyModel& model, const std::string& what,
               int& index, std::string& error);
/// Observed obstacles; unnamed ones get "observed_<first_number + i>". False with `error` when a
/// pose or size is not finite or a footprint size is not positive.
bool fromObstacleMsgs(const std::vector<asm_msgs::Obstacle>& msgs, std::size_t first_number,
                      std::vector<ObstacleSpec>& obstacles, std::string& error);
/// Impassable edges (ids to indices). False with `error` when an id is unknown or repeated or
/// the approach is neither -1 nor 0 .. K-1.
bool fromImpassableMsgs(const std::vector<asm_msgs::ImpassableEdge>& msgs,
                        const AssemblyModel& model, std::vector<ImpassableEdge>& edges,
                        std::string& error);

/// The static frames `world` -> `structure` (the placement) and `world` -> `storage`.
std::vector<geometry_msgs::TransformStamped> staticFrames(const GoalSpec& goal,
                                                          const ros::Time& stamp);

/// The node's markers, in `world`: a DELETEALL first, then the room (floor, walls), the goal's
/// obstacles and the observed ones, the storage area and the components in their slots, the
/// target structure, and (when `plan` is not null) the plan's drive paths, setup paths and
/// step numbers. Namespaces: room, obstacles, observed_obstacles, storage, structure,
/// plan_paths, setup_paths, step_numbers.
visualization_msgs::MarkerArray makeMarkers(const AssemblyModel& model,
                                            const std::vector<ObstacleSpec>& observed,
                                            const Plan* plan, const ros::Time& stamp);

}  // namespace node
}  // namespace asm_planner
