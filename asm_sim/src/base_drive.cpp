/// @file base_drive.cpp
/// The skid-steer base's wheels: unicycle kinematics with acceleration limits, wheel slip
/// (ground truth) against wheel encoders (odometry), the localiser's fixes fused into the
/// belief, the contact stop (COLLISION_STOP); and the collision look-ahead a Goto stops on
/// (BLOCKED).
#include <algorithm>
#include <cmath>

#include "sim_internal.h"

namespace asm_sim
{
bool SimWorld::lookAheadBlocked(double v, double w, double remaining, std::string& what, int* body,
                                double turn_left) const
{
  std::vector<Pose2D> probes;
  if (std::fabs(v) > 1e-3)
  {
    const double s =
        std::min(v * v / (2.0 * config_.max_accel) + config_.stop_margin, remaining + 0.02);
    const double dir = v > 0 ? 1.0 : -1.0;
    const double turn = w * s / std::max(std::fabs(v), 0.05);
    for (int k = 1; k <= 3; ++k)
    {
      const double f = k / 3.0;
      const double yaw = truth_.yaw + turn * f * 0.5;
      probes.push_back({truth_.x + dir * s * f * std::cos(yaw),
                        truth_.y + dir * s * f * std::sin(yaw), truth_.yaw + turn * f});
    }
  }
  else if (std::fabs(w) > 1e-3)
  {
    // Up to 0.16 rad ahead, but not past the end of the turn (+ 0.02 rad): a planned turn may end
    // close to something.
    for (int k = 1; k <= 2; ++k)
    {
      const double a = std::min(0.08 * k, turn_left + 0.02);
      probes.push_back({truth_.x, truth_.y, truth_.yaw + (w > 0 ? a : -a)});
    }
  }
  for (const auto& p : probes)
  {
    const std::vector<int> hits = robotContacts(p);
    if (!hits.empty())
    {
      what = collision_->name(hits.front());
      if (body)
        *body = hits.front();
      return true;
    }
  }
  return false;
}

void SimWorld::driveBase(double v_target, double w_target, double h)
{
  // Acceleration limits on the commanded body velocities.
  const double dv = config_.max_accel * h, dw = config_.max_alpha * h;
  v_cmd_ = std::clamp(v_target, v_cmd_ - dv, v_cmd_ + dv);
  w_cmd_ = std::clamp(w_target, w_cmd_ - dw, w_cmd_ + dw);
  if (std::fabs(v_cmd_) < 1e-9 && std::fabs(w_cmd_) < 1e-9)
  {
    v_cmd_ = w_cmd_ = v_actual_ = w_actual_ = 0.0;
    return;
  }
  const double track = model_->goal().manipulator.footprint[1];
  double left = v_cmd_ - w_cmd_ * track / 2, right = v_cmd_ + w_cmd_ * track / 2;
  if (faultActive(FaultType::WHEEL_STALL))
    left = right = 0.0;
  // Encoders measure the wheels; the ground sees them slip (skid-steer: more while turning).
  const double sl = slip_bias_[0] + rng_.normal(config_.slip_noise_std);
  const double sr = slip_bias_[1] + rng_.normal(config_.slip_noise_std);
  const double la = left * (1.0 - sl), ra = right * (1.0 - sr);
  const double v_meas = (left + right) / 2, w_meas = (right - left) / track;
  v_actual_ = (la + ra) / 2;
  w_actual_ = (ra - la) / track * (1.0 - config_.turn_slip);
  const Pose2D before = truth_;
  auto integrate = [h](Pose2D& p, double v, double w)
  {
    const double mid = p.yaw + w * h / 2;
    p.x += v * h * std::cos(mid);
    p.y += v * h * std::sin(mid);
    p.yaw = wrapAngle(p.yaw + w * h);
  };
  integrate(truth_, v_actual_, w_actual_);
  integrate(odom_, v_meas, w_meas);
  const double moved = (std::fabs(v_meas) + std::fabs(w_meas) * track / 2) * h;
  belief_travel_ += moved;
  if (config_.localise_every > 0.0)
  {
    travelled_ += moved;
    if (travelled_ >= config_.localise_every)
    {
      travelled_ = 0.0;
      const Pose2D fix{truth_.x + rng_.normal(config_.localise_std),
                       truth_.y + rng_.normal(config_.localise_std),
                       wrapAngle(truth_.yaw + rng_.normal(config_.localise_std / 5))};
      // The Kalman gain of the fix against the belief (the same for the yaw: both variances
      // scale by 1/25 there).
      const double belief = belief_std_ + config_.drift_per_m * belief_travel_;
      const double p = belief * belief, r = config_.localise_std * config_.localise_std;
      const double gain = p + r > 0.0 ? p / (p + r) : 1.0;
      odom_.x += gain * (fix.x - odom_.x);
      odom_.y += gain * (fix.y - odom_.y);
      odom_.yaw = wrapAngle(odom_.yaw + gain * wrapAngle(fix.yaw - odom_.yaw));
      belief_std_ = std::sqrt((1.0 - gain) * p);
      belief_travel_ = 0.0;
    }
  }
  if (!robotContacts(truth_).empty() && robotContacts(before).empty())
  {
    const int hit = robotContacts(truth_).front();
    const std::string what = collision_->name(hit);
    truth_ = before;
    v_cmd_ = w_cmd_ = v_actual_ = w_actual_ = 0.0;
    const bool was_running = state_.running();
    finish(ResultCode::COLLISION_STOP, "contact with " + what);
    if (was_running)
      state_.obstacle_body = hit;
  }
  const BodyPose p = collision_->pose(robot_body_);
  collision_->setPose(robot_body_, {truth_.x, truth_.y, p.z, truth_.yaw});
  updateCarried();
}

}  // namespace asm_sim
