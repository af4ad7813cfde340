/// @file ros_config.cpp
/// rosparam -> ExecutiveConfig.
#include "ros_config.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>

namespace asm_executive
{
namespace
{
bool toNumber(const XmlRpc::XmlRpcValue& v, double& out)
{
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    out = static_cast<int>(const_cast<XmlRpc::XmlRpcValue&>(v));
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    out = static_cast<double>(const_cast<XmlRpc::XmlRpcValue&>(v));
  else
    return false;
  return true;
}

bool readLimits(XmlRpc::XmlRpcValue& v, const std::string& name, RetryLimits& limits,
                std::string& error)
{
  if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
  {
    error = name + ": must be a map {FAILURE_TYPE: retries}";
    return false;
  }
  for (auto& kv : v)
  {
    FailureType t;
    if (!parseFailureType(kv.first, t))
    {
      error = name + "/" + kv.first + ": unknown failure type";
      return false;
    }
    if (kv.second.getType() != XmlRpc::XmlRpcValue::TypeInt || static_cast<int>(kv.second) < 0)
    {
      error = name + "/" + kv.first + ": must be an integer >= 0";
      return false;
    }
    limits[t] = static_cast<int>(kv.second);
  }
  return true;
}
}  // namespace

bool loadConfig(const ros::NodeHandle& pnh, ExecutiveConfig& config, std::string& error)
{
  XmlRpc::XmlRpcValue v;
  if (pnh.getParam("retry_limits", v) &&
      !readLimits(v, "~retry_limits", config.retry_limits, error))
    return false;
  if (pnh.getParam("behaviour_retry_limits", v))
  {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    {
      error = "~behaviour_retry_limits: must be a map {Kind: {FAILURE_TYPE: retries}}";
      return false;
    }
    for (auto& kv : v)
    {
      BehaviourKind k;
      if (!parseBehaviourKind(kv.first, k))
      {
        error = "~behaviour_retry_limits/" + kv.first + ": unknown behaviour kind";
        return false;
      }
      RetryLimits limits;
      if (!readLimits(kv.second, "~behaviour_retry_limits/" + kv.first, limits, error))
        return false;
      config.behaviour_retry_limits[k] = limits;
    }
  }
  if (pnh.getParam("timeouts", v))
  {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    {
      error = "~timeouts: must be a map {Kind: seconds}";
      return false;
    }
    for (auto& kv : v)
    {
      BehaviourKind k;
      double s = 0.0;
      if (!parseBehaviourKind(kv.first, k))
      {
        error = "~timeouts/" + kv.first + ": unknown behaviour kind";
        return false;
      }
      if (!toNumber(kv.second, s) || s < 0.0)
      {
        error = "~timeouts/" + kv.first + ": must be a number of seconds >= 0";
        return false;
      }
      config.timeouts[k] = s;
    }
  }
  pnh.param("retry_delay", config.retry_delay, config.retry_delay);
  pnh.param("max_repairs_per_step", config.max_repairs_per_step, config.max_repairs_per_step);
  pnh.param("max_replans", config.max_replans, config.max_replans);
  pnh.param("operator_mode", config.operator_mode, config.operator_mode);
  pnh.param("crane_parallel", config.crane_parallel, config.crane_parallel);
  pnh.param("align_before_grasp", config.align_before_grasp, config.align_before_grasp);
  pnh.param("dock_align", config.dock_align, true);
  pnh.param("pre_align_distance", config.pre_align_distance, 1.5);
  pnh.param("align_interval", config.align_interval, 3.0);
  pnh.param("relocalise_on_retry", config.relocalise_on_retry, true);
  pnh.param("look_around", config.look_around, true);
  pnh.param("look_back_distance", config.look_back_distance, 0.4);
  if (!std::isfinite(config.look_back_distance) || config.look_back_distance > 1.5)
  {
    error =
        "~look_back_distance: must be a number <= 1.5 m (the base's longest reverse; <= 0: "
        "off), not " +
        std::to_string(config.look_back_distance);
    return false;
  }
  pnh.param("pickup_attempts", config.pickup_attempts, config.pickup_attempts);
  if (config.pickup_attempts < 0 || config.pickup_attempts > 10)
  {
    error = "~pickup_attempts: must be an integer from 0 to 10, not " +
            std::to_string(config.pickup_attempts);
    return false;
  }
  pnh.param("redock_distance", config.redock_distance, 0.15);
  pnh.param("redock_yaw", config.redock_yaw, 0.2);
  if (!std::isfinite(config.redock_distance) || !std::isfinite(config.redock_yaw) ||
      config.redock_distance > 1.5 || config.redock_yaw > M_PI)
  {
    error =
        "~redock_distance and ~redock_yaw: must be numbers, at most 1.5 m and pi rad (<= 0: "
        "off)";
    return false;
  }
  if (config.retry_delay < 0.0)
  {
    error = "~retry_delay: must be >= 0";
    return false;
  }
  if (config.max_repairs_per_step < 0 || config.max_replans < 0)
  {
    error = "~max_repairs_per_step and ~max_replans: must be >= 0";
    return false;
  }
  std::vector<std::string> only;
  if (pnh.getParam("operator_only", only))
  {
    config.operator_only.clear();
    for (const std::string& s : only)
    {
      FailureType t;
      if (!parseFailureType(s, t))
      {
        error = "~operator_only: unknown failure type " + s;
        return false;
      }
      config.operator_only.insert(t);
    }
  }
  return true;
}

}  // namespace asm_executive
