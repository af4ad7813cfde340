/// @file sim_report.cpp
#include "asm_sim/sim_report.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace asm_sim
{
namespace
{
// asm_msgs/BehaviourOutcome.msg
const char* const OUTCOME_NAMES[] = {
    "SUCCESS",           "BLOCKED",        "STALLED",      "MARKERS_NOT_VISIBLE",
    "GRASP_FAILED",      "MISALIGNED",     "BRACE_FAILED", "REPOSITION_FAILED",
    "CONNECTION_FAILED", "COLLISION_STOP", "TIMEOUT",      "PREEMPTED",
    "DROPPED",           "ESTOP"};
constexpr int REPOSITION_FAILED = 7;
}  // namespace

int outcomeCode(ResultCode code, BehaviourKind kind)
{
  switch (code)
  {
    case ResultCode::SUCCESS:
      return 0;
    case ResultCode::BLOCKED:
      return 1;
    case ResultCode::STALLED:
      return 2;
    case ResultCode::MARKERS_NOT_VISIBLE:
      return 3;
    case ResultCode::GRASP_FAILED:
      return 4;
    case ResultCode::MISALIGNED:
      return 5;
    case ResultCode::BRACE_FAILED:
      return kind == BehaviourKind::REPOSITION ? REPOSITION_FAILED : 6;
    case ResultCode::COLLISION_STOP:
      return 9;
    case ResultCode::TIMEOUT:
      return 10;
    case ResultCode::PREEMPTED:
      return 11;
    case ResultCode::DROPPED:
      return 12;
    case ResultCode::ESTOP:
      return 13;
  }
  return 11;
}

const char* outcomeName(int code)
{
  if (code < 0 || code > 13)
    return "UNKNOWN";
  return OUTCOME_NAMES[code];
}

int resolveComponent(const asm_planner::AssemblyModel& model, int index, const std::string& id,
                     std::string& error)
{
  if (index >= 0 && index < model.size() && (id.empty() || model.component(index).id == id))
    return index;
  for (int i = 0; i < model.size(); ++i)
    if (!id.empty() && model.component(i).id == id)
      return i;
  error = "no component " + (id.empty() ? "with index " + std::to_string(index)
                                        : "'" + id + "' (index " + std::to_string(index) + ")");
  return -1;
}

int matchingApproach(const asm_planner::AssemblyModel& model, int component, const Pose2D& pose,
                     double tolerance, double yaw_tolerance)
{
  if (component < 0 || component >= model.size())
    return -1;
  const auto& approaches = model.component(component).approaches;
  int best = -1;
  double best_d = tolerance;
  for (size_t k = 0; k < approaches.size(); ++k)
  {
    const double d = std::hypot(approaches[k].x - pose.x, approaches[k].y - pose.y);
    const double dyaw = std::fabs(std::remainder(approaches[k].yaw - pose.yaw, 2.0 * M_PI));
    if (d <= best_d && dyaw <= yaw_tolerance)
    {
      best = static_cast<int>(k);
      best_d = d;
    }
  }
  return best;
}

bool setConfigValue(SimConfig& config, const std::string& name, double value, std::string& error)
{
  static const std::pair<const char*, double SimConfig::*> FIELDS[] = {
      {"max_speed", &SimConfig::max_speed},
      {"max_omega", &SimConfig::max_omega},
      {"max_accel", &SimConfig::max_accel},
      {"max_alpha", &SimConfig::max_alpha},
      {"lookahead", &SimConfig::lookahead},
      {"rotate_threshold", &SimConfig::rotate_threshold},
      {"rotate_exit", &SimConfig::rotate_exit},
      {"max_reverse", &SimConfig::max_reverse},
      {"corner_angle", &SimConfig::corner_angle},
      {"corner_reach", &SimConfig::corner_reach},
      {"goal_reach", &SimConfig::goal_reach},
      {"heading_gain", &SimConfig::heading_gain},
      {"stop_margin", &SimConfig::stop_margin},
      {"rejoin_distance", &SimConfig::rejoin_distance},
      {"turn_rejoin", &SimConfig::turn_rejoin},
      {"max_backup", &SimConfig::max_backup},
      {"blocked_wait", &SimConfig::blocked_wait},
      {"stall_time", &SimConfig::stall_time},
      {"stall_progress", &SimConfig::stall_progress},
      {"max_substep", &SimConfig::max_substep},
      {"slip_bias_std", &SimConfig::slip_bias_std},
      {"slip_noise_std", &SimConfig::slip_noise_std},
      {"turn_slip", &SimConfig::turn_slip},
      {"localise_every", &SimConfig::localise_every},
      {"localise_std", &SimConfig::localise_std},
      {"drift_per_m", &SimConfig::drift_per_m},
      {"pick_tolerance", &SimConfig::pick_tolerance},
      {"pick_yaw_tolerance", &SimConfig::pick_yaw_tolerance},
      {"install_tolerance", &SimConfig::install_tolerance},
      {"install_yaw_tolerance", &SimConfig::install_yaw_tolerance},
      {"place_noise", &SimConfig::place_noise},
      {"grasp_time", &SimConfig::grasp_time},
      {"place_time", &SimConfig::place_time},
      {"release_time", &SimConfig::release_time},
      {"camera_fov", &SimConfig::camera_fov},
      {"camera_range", &SimConfig::camera_range},
      {"camera_height", &SimConfig::camera_height},
      {"align_time", &SimConfig::align_time},
      {"align_residual", &SimConfig::align_residual},
      {"brace_time", &SimConfig::brace_time},
      {"crane_speed", &SimConfig::crane_speed}};
  for (const auto& [field, member] : FIELDS)
    if (name == field)
    {
      if (!std::isfinite(value) || value < 0.0 || (name == "max_substep" && value == 0.0))
      {
        error = name + ": " + std::to_string(value) + " must be a finite number >= 0";
        return false;
      }
      config.*member = value;
      return true;
    }
  error = name + ": not a simulator constant (SimConfig in asm_sim/sim_types.h)";
  return false;
}

Pose2D compose(const Pose2D& a, const Pose2D& b)
{
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y,
          std::remainder(a.yaw + b.yaw, 2.0 * M_PI)};
}

Pose2D inverse(const Pose2D& a)
{
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, std::remainder(-a.yaw, 2.0 * M_PI)};
}

void OdomFrames::jump(const Pose2D& before, const Pose2D& after)
{
  // odom -> base_link stays odomToBase(before); world -> odom becomes after ∘ (that)⁻¹.
  correction_ = compose(after, inverse(odomToBase(before)));
}

double StepPacer::next(double now, double dt, double rate)
{
  if (!(rate > 0.0))
  {
    deadline_ = now;
    return now;
  }
  if (deadline_ < 0.0 || deadline_ < now - max_lag_)
    deadline_ = now;
  deadline_ += dt / rate;
  return deadline_;
}

}  // namespace asm_sim
