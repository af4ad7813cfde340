/// @file sim_ros.h
/// sim_node's conversions between asm_msgs / geometry_msgs and asm_sim_core: behaviour goals to
/// requests, states to results, the world to SimState, SimFaultStatus, tf and markers.
#pragma once

#include <string>
#include <vector>

#include <asm_msgs/AlignAction.h>
#include <asm_msgs/BehaviourOutcome.h>
#include <asm_msgs/BraceAction.h>
#include <asm_msgs/GotoAction.h>
#include <asm_msgs/ManipulateAction.h>
#include <asm_msgs/Obstacle.h>
#include <asm_msgs/RepositionAction.h>
#include <asm_msgs/SimFaultStatus.h>
#include <asm_msgs/SimState.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "asm_sim/sim_world.h"

namespace asm_sim
{
/// Frame names (asm DESIGN: REP 105; the simulator's own frames under `sim/`).
constexpr const char* WORLD_FRAME = "world";
constexpr const char* ODOM_FRAME = "odom";
constexpr const char* BASE_FRAME = "base_link";
constexpr const char* TRUE_BASE_FRAME = "sim/base_link";
/// The structure as the crane moved it (planner_node publishes the static `structure`).
constexpr const char* SIM_STRUCTURE_FRAME = "sim/structure";

/// @name Geometry
///@{
geometry_msgs::Pose2D toMsg(const Pose2D& pose);
Pose2D fromMsg(const geometry_msgs::Pose2D& pose);
geometry_msgs::Pose toMsg(const BodyPose& pose);
/// Yaw of a quaternion (rotation about z).
double yawOf(const geometry_msgs::Quaternion& q);
/// A planar transform parent -> child.
geometry_msgs::TransformStamped transformMsg(const Pose2D& pose, const std::string& parent,
                                             const std::string& child, const ros::Time& stamp);
///@}

/// @name Goals to requests (the executive's meaning, as asm_executive/test/fake_behaviours.py)
/// The ones that can fail return false with `error`; the goal then ends ABORTED.
///@{
GotoRequest gotoRequest(const asm_msgs::GotoGoal& goal);
AlignRequest alignRequest(const asm_msgs::AlignGoal& goal);
/// GRASP -> GRASP (held for approach 0 until a carrying Goto names the approach), INSTALL ->
/// PLACE at install_pose (`structure` frame), PLACE -> RETURN to the storage slot.
bool manipulateRequest(const asm_msgs::ManipulateGoal& goal, const SimWorld& world,
                       ManipulateRequest& request, std::string& error);
bool braceRequest(const asm_msgs::BraceGoal& goal, const SimWorld& world, BraceRequest& request,
                  std::string& error);
RepositionRequest repositionRequest(const asm_msgs::RepositionGoal& goal);
///@}

/// The outcome of a finished (or failed-at-start) behaviour.
asm_msgs::BehaviourOutcome outcomeMsg(const BehaviourState& state);
/// The obstacle a failed Goto observed (BLOCKED / COLLISION_STOP), if it is a static box that is
/// not a wall or the floor.
std::vector<asm_msgs::Obstacle> observedObstacles(const SimWorld& world,
                                                  const BehaviourState& state);
/// Where the behaviour ended, `world`: the believed base pose, or for Brace / Reposition the
/// braced component (the hook).
geometry_msgs::Pose2D finalPose(const SimWorld& world, BehaviourKind kind);

/// The whole simulated state.
asm_msgs::SimState stateMsg(const SimWorld& world, const ros::Time& stamp);
/// Every fault and the emergency stop.
asm_msgs::SimFaultStatus faultStatusMsg(const SimWorld& world, const ros::Time& stamp);
/// Walls, obstacles, fault bodies, components (coloured by location), the robot (truth) and its
/// belief, the crane workspace and hook, in `world`.
visualization_msgs::MarkerArray worldMarkers(const SimWorld& world, const ros::Time& stamp);

}  // namespace asm_sim
