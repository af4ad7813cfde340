/// @file sim_report.h
/// What sim_node reports, computed without ROS: the behaviour outcome codes of asm_msgs, the
/// REP 105 frames (world -> odom -> base_link) from the simulator's belief, and the pacing of
/// the simulation loop against the wall clock.
#pragma once

#include <string>

#include "asm_planner/assembly_model.h"
#include "asm_sim/sim_types.h"

namespace asm_sim
{
/// asm_msgs/BehaviourOutcome's code for a result (the values are checked against the message in
/// sim_node). A crane refusal during Reposition is REPOSITION_FAILED; everything else maps by
/// name.
int outcomeCode(ResultCode code, BehaviourKind kind);
/// Upper-case name of an outcome code of outcomeCode() ("SUCCESS", "REPOSITION_FAILED", ...).
const char* outcomeName(int code);

/// The component a goal means: `index` when it is valid and agrees with `id` (or `id` is
/// empty), else the component named `id`; -1 with `error` when neither names one.
int resolveComponent(const asm_planner::AssemblyModel& model, int index, const std::string& id,
                     std::string& error);
/// The approach pose of `component` within `tolerance` m and `yaw_tolerance` rad of `pose`
/// (the closest), or -1.
int matchingApproach(const asm_planner::AssemblyModel& model, int component, const Pose2D& pose,
                     double tolerance = 0.3, double yaw_tolerance = 0.35);

/// Sets the SimConfig field `name` (its C++ name, e.g. "slip_noise_std"; sim_node's
/// ~config/NAME) to `value`. False with `error` for an unknown name or a negative value.
bool setConfigValue(SimConfig& config, const std::string& name, double value, std::string& error);

/// a ∘ b for planar poses.
Pose2D compose(const Pose2D& a, const Pose2D& b);
/// a⁻¹.
Pose2D inverse(const Pose2D& a);

/// The odometry frames of REP 105. `base_link` is where the robot believes it stands
/// (SimWorld::odomPose, in `world`). odom -> base_link is continuous; every jump of the belief
/// (an Align resets the odometry) goes into world -> odom, the correction.
class OdomFrames
{
 public:
  /// odom coincides with world at the start.
  OdomFrames() = default;
  /// The belief jumped from `before` to `after` without motion (Align): keeps odom -> base_link
  /// where it was and moves world -> odom.
  void jump(const Pose2D& before, const Pose2D& after);
  /// world -> odom.
  const Pose2D& worldToOdom() const { return correction_; }
  /// odom -> base_link for the current belief.
  Pose2D odomToBase(const Pose2D& belief) const { return compose(inverse(correction_), belief); }

 private:
  Pose2D correction_{0.0, 0.0, 0.0};
};

/// Paces simulation steps against the wall clock. Rate r: one step of dt takes dt / r wall
/// seconds; r <= 0: as fast as possible. A loop that falls more than `max_lag` behind starts
/// afresh instead of catching up in a burst.
class StepPacer
{
 public:
  explicit StepPacer(double max_lag = 0.1) : max_lag_(max_lag) {}
  /// Wall time (s) at which the next step of `dt` may run, given the wall time `now` and the
  /// rate; call once per step.
  double next(double now, double dt, double rate);

 private:
  double max_lag_;
  double deadline_ = -1.0;
};

}  // namespace asm_sim
