/// @file drive_internal.h
/// Helpers shared by the drive planner's translation units (not installed).
#pragma once

#include <cstdio>
#include <string>

#include "asm_planner/goal.h"

namespace asm_planner
{
namespace drive_detail
{
/// "(x, y)" with centimetres, for failure reasons.
inline std::string formatPose(const Pose2D& p)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f)", p.x, p.y);
  return buf;
}
}  // namespace drive_detail
}  // namespace asm_planner
