/// @file sim_internal.h
/// State of the running behaviours and small geometry helpers shared by the SimWorld sources.
#pragma once

#include <cmath>
#include <vector>

#include "asm_sim/sim_world.h"

namespace asm_sim
{
/// Angle wrapped to [-pi, pi].
inline double wrapAngle(double a)
{
  return std::remainder(a, 2.0 * M_PI);
}

/// The running Goto.
struct SimWorld::Goto
{
  GotoRequest request;
  std::vector<Pose2D> path;        ///< odometry pose at start, then the waypoints
  std::vector<double> cumulative;  ///< arc length at each path vertex
  std::vector<char> reverse;       ///< per segment: drive it backwards
  /// Per path vertex: the waypoint yaws the base turns through in place there, in order, before
  /// it drives on (or, at the goal, before the final yaw); empty unless the planner's turns there
  /// (each the shorter way between consecutive waypoint yaws) go the long way round, which a
  /// turn straight onto the next segment would not sweep.
  struct ViaTurn
  {
    double yaw = 0.0;
    int direction = 0;  ///< +1 counter-clockwise, -1 clockwise: the planner's way; 0: shorter
  };
  std::vector<std::vector<ViaTurn>> via;
  std::size_t via_vertex = 0;  ///< the next vertex with via yaws (path.size(): none left)
  std::size_t via_done = 0;    ///< of its via yaws, those turned to
  double length = 0.0;
  double s = 0.0;  ///< arc length of the projection of the odometry pose
  bool turning_final = false;
  bool turning = false;         ///< turning in place towards the path (hysteresis)
  double best_remaining = 0.0;  ///< smallest remaining distance (+ yaw error) seen
  double last_progress = 0.0;   ///< time of the last progress
  double blocked_since = -1.0;
  double backed = 0.0;  ///< distance backed up to get clear (m)
  double deadline = 0.0;
};

/// A behaviour that takes a fixed time (Align, Manipulate, Brace) or moves the crane.
struct SimWorld::Timed
{
  BehaviourKind kind = BehaviourKind::NONE;
  double duration = 0.0;
  double elapsed = 0.0;
  AlignRequest align;
  ManipulateRequest manipulate;
  BraceRequest brace;
  RepositionRequest reposition;
  double moved = 0.0;  ///< REPOSITION: distance moved so far
};
}  // namespace asm_sim
