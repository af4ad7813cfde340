/// @file reachability.h
/// A proof that components can no longer be installed: a resolution-complete search of the
/// robot's configuration space (x, y, yaw) carrying a component from its pick pose to its
/// approach poses, over a grid whose cells count as blocked only when every pose in them
/// collides. The grid over-approximates the free space, so "no path on the grid" proves that no
/// path exists for a holonomic base (and so for the skid-steer one) in the planner's geometry.
/// Used to tell an unrecoverable fault (a box that cuts off a lane) from a planner that did not
/// find the way. See asm_planner/README.motion.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/outcome.h"

namespace asm_planner
{
/// How the robot may move in checkInstallable().
enum class ReachabilityModel
{
  /// Any motion in (x, y, yaw) (sideways too) over a grid that over-approximates the free
  /// space: "impossible" is a proof for any base, a skid-steer one included.
  HOLONOMIC,
  /// The skid-steer base's own motions on a lattice: turns in place between 16 headings and
  /// straight drives along them, checked with the planner's geometry (MotionWorld) and its
  /// drive policy (DRIVE_MARGIN from walls and obstacles, but within the docking distance of
  /// the pick and approach poses). Exhaustive at the lattice's resolution, not a proof: a
  /// path at other headings may exist, and the snap of the goal pose to the lattice (at most
  /// half a cell diagonal) is not checked.
  SKID_STEER,
};

/// Grid of the search.
struct ReachabilityOptions
{
  ReachabilityModel model = ReachabilityModel::HOLONOMIC;
  double resolution = 0.05;  ///< cell side (m)
  int yaw_steps = 144;       ///< yaw slices of the full turn (2.5 degrees)
  /// HOLONOMIC: clearance kept from the walls, the goal's obstacles and the observed obstacles
  /// (m): a pose closer than this to one of them counts as colliding (the drive planner keeps
  /// DRIVE_MARGIN from those on every drive between its docking segments). 0: true contact.
  double fixed_margin = 0.0;
  /// SKID_STEER: the distance near the pick and approach poses where the drive margin is not
  /// kept (the drive planner's DriveOptions::dock_distance).
  double dock_distance = 0.6;
  /// Most grid states to classify in all (0: no limit); then TIMEOUT and no verdict.
  uint64_t max_states = 0;
  /// SKID_STEER: keep the drive margin from everything, the structure and the storage too (the
  /// drive planner's preferred drives, which a drifting base can follow), not from walls and
  /// obstacles only.
  bool margin_everywhere = false;
};

/// The world of the proof: what stands where when the question is asked.
struct ReachabilityQuery
{
  std::vector<ObstacleSpec> obstacles;  ///< observed obstacles (always obstacles)
  std::vector<int> installed;           ///< installed components: obstacles, not asked about
  /// Components out of their slots and not installed (carried, dropped): their slots are free
  /// and they count as installable (nothing is proved about them).
  std::vector<int> away;
};

/// The verdict on one component that is not installed.
struct ComponentReachability
{
  int component = -1;
  bool possible = false;  ///< false: proved impossible
  std::string reason;     ///< why impossible ("" when possible)
  uint64_t states = 0;    ///< grid states its searches explored
  /// SKID_STEER, possible: the path found: the pick pose, the lattice poses (a turn in place
  /// where consecutive ones share a position, else a straight step along their heading), the
  /// approach pose (at most half a cell diagonal from the last lattice pose). Empty otherwise.
  std::vector<Pose2D> path;
};

/// The verdict on every component that is not installed.
struct ReachabilityResult
{
  /// SUCCESS: nothing proved impossible; INFEASIBLE: some component can never be installed
  /// (the message names the first); TIMEOUT: options.max_states ran out (no verdicts);
  /// INVALID_REQUEST: bad options or component indices.
  Outcome outcome;
  std::vector<ComponentReachability> components;
  uint64_t states = 0;  ///< grid states explored in all
  double seconds = 0.0;
};

/// Which components not installed can never be installed, whatever the order and the plan.
///
/// A component c is possible when the robot, carrying c as the planner's model holds it for one
/// of its approaches (MotionWorld::carriedYaw), can move from c's pick pose to that approach
/// pose among the walls, the goal's obstacles, the observed obstacles, the installed components
/// and the stored components that are not (yet) possible. Possible components leave their slots
/// (the check is repeated until nothing changes), so an order that clears a way is found. The
/// structure still to be built is left out: every relaxation only widens the free space, so an
/// impossible verdict is a proof (up to the planner's geometry: planar boxes, the carried
/// component held rigidly ahead), while a possible verdict promises nothing.
///
/// Before any search, the poses the planner's model fixes are checked exactly (MotionWorld)
/// against what stays (walls, obstacles, observed obstacles, installed components): the base at
/// c's pick pose, and per approach c held at the pick pose and at the approach pose. A pick pose
/// that collides, or every approach ruled out, makes c impossible without a search.
///
/// Grid: a cell of side r and a yaw slice of width d are blocked when some part of the robot
/// (its base, the carried component) at the cell's centre and the slice's middle yaw, eroded by
/// a, overlaps an obstacle eroded by b with a + b > r / sqrt(2) + rho * d / 2 (rho: the part's
/// farthest point from the base centre): no pose of the cell and slice moves a point of the part
/// farther than that, so every one of them collides. Deterministic; single-threaded.
ReachabilityResult checkInstallable(const AssemblyModel& model, const ReachabilityQuery& query,
                                    const ReachabilityOptions& options = ReachabilityOptions());

}  // namespace asm_planner
