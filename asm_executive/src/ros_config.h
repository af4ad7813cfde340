/// @file ros_config.h
/// ExecutiveConfig from rosparam (config/executive.yaml documents every parameter).
#pragma once

#include <string>

#include <ros/ros.h>

#include "asm_executive/config.h"

namespace asm_executive
{
/// Reads the recovery policy under `pnh` into `config` (missing parameters keep their defaults):
/// `retry_limits` {TYPE: n} (merged over the defaults), `behaviour_retry_limits` {Kind: {TYPE: n}},
/// `retry_delay`, `timeouts` {Kind: s}, `max_repairs_per_step`, `max_replans`, `operator_mode`,
/// `operator_only` [TYPE...], `crane_parallel`. False with `error` naming the parameter when a
/// value is malformed (unknown type or kind, negative number).
bool loadConfig(const ros::NodeHandle& pnh, ExecutiveConfig& config, std::string& error);

}  // namespace asm_executive
