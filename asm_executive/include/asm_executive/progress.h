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
  double structure_dx = 0.0;  ///< WorldState::structure_dx
  double structure_dy = 0.0;
  RecoveryCounters recoveries;
  InFlight in_flight;             ///< the gripper operation sent and not answered (if any)
  std::vector<StepParams> steps;  ///< the current plan
  int next_step = 0;              ///< first step of `steps` not yet done
};

/// The progress of `world` with the current plan.
Progress makeProgress(const WorldState& world, const std::vector<StepParams>& steps, int next_step);
/// Restores the world state saved in `progress` (installed, carried, braced, pose, counters).
void applyProgress(const Progress& progress, WorldState& world);

/// Makes a restarted executive's progress agree with what the gripper holds now (`held`: a
/// component index, -1 for nothing), using the operation that was in flight when it stopped:
/// an INSTALL whose component left the gripper finished (installed; a placement beyond the
/// tolerance shows in the structure check, not here), a PLACE likewise (the component is back
/// in its slot), a GRASP with the component in the gripper finished; an operation whose
/// component is still held (or, for a GRASP, not held) did not happen. Sets carried to `held`
/// and clears in_flight. Returns false, with `message` saying what disagrees and nothing
/// changed, when the gripper contradicts the progress in a way the record does not explain
/// (another component, or a mismatch with nothing in flight); otherwise `message` says what
/// was concluded ("" when nothing was in flight and the gripper agrees).
bool reconcileInFlight(Progress& progress, int held, std::string& message);

/// YAML text of a progress.
std::string progressToYaml(const Progress& progress);
/// Parses progressToYaml's output; false with `error` set (field and problem) when malformed.
bool progressFromYaml(const std::string& text, Progress& progress, std::string* error = nullptr);
/// Writes progressToYaml to `path`; false with `error` on I/O failure.
bool saveProgress(const std::string& path, const Progress& progress, std::string* error = nullptr);
/// Reads a file written by saveProgress.
bool loadProgress(const std::string& path, Progress& progress, std::string* error = nullptr);

}  // namespace asm_executive
