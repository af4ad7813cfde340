/// @file progress.h
/// Saved progress: what a restarted executive needs to resume (by re-planning from the installed
/// set, or by running the saved steps). A small YAML document.
#pragma once

#include <string>
#include <vector>

#include "asm_executive/types.h"
#include "asm_executive/world_state.h"

namespace asm_executive
{
/// The executive's progress.
struct Progress
{
  std::vector<int> installed;  ///< ascending
  int carried = -1;
  int braced = -1;
  bool has_robot_pose = false;
  Pose2D robot_pose;
  RecoveryCounters recoveries;
  std::vector<StepParams> steps;  ///< the current plan
  int next_step = 0;              ///< first step of `steps` not yet done
};

/// The progress of `world` with the current plan.
Progress makeProgress(const WorldState& world, const std::vector<StepParams>& steps, int next_step);
/// Restores the world state saved in `progress` (installed, carried, braced, pose, counters).
void applyProgress(const Progress& progress, WorldState& world);

/// YAML text of a progress.
std::string progressToYaml(const Progress& progress);
/// Parses progressToYaml's output; false with `error` set (field and problem) when malformed.
bool progressFromYaml(const std::string& text, Progress& progress, std::string* error = nullptr);
/// Writes progressToYaml to `path`; false with `error` on I/O failure.
bool saveProgress(const std::string& path, const Progress& progress, std::string* error = nullptr);
/// Reads a file written by saveProgress.
bool loadProgress(const std::string& path, Progress& progress, std::string* error = nullptr);

}  // namespace asm_executive
