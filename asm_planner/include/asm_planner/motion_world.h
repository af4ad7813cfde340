/// @file motion_world.h
/// The collision world of the motion-evaluated edge evaluator: FCL boxes for the walls, the
/// obstacles, the components lying in storage and the installed components of a partial
/// structure, queried with the robot's footprint (optionally carrying a component). Every box is
/// extruded from the floor to its top, so the world is effectively planar (the robot is a ground
/// vehicle). See asm_planner/README.motion.md.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/state_table.h"

namespace asm_planner
{
/// Height of the robot's footprint box (m): it overlaps every other box in z.
constexpr double ROBOT_HEIGHT = 0.6;
/// The carried component's box is shrunk by this much on each side (m), so that it may touch
/// the components it is installed against.
constexpr double CARRY_MARGIN = 0.01;
/// With MotionWorld::setWide(true) the robot and the carried component are grown by this much on
/// each side (m): the clearance drives keep between docking, for a controller that does not
/// track a path exactly (the carried component still may touch the components it joins).
constexpr double DRIVE_MARGIN = 0.08;

/// A box standing on the floor: centre (x, y), rotated by `yaw`, `length` along yaw, `width`
/// across, from z = 0 to z = `height`.
struct WorldBox
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;
};

/// What a world object is; decides when it counts as an obstacle.
enum class WorldObjectKind
{
  WALL,       ///< always
  OBSTACLE,   ///< goal-file obstacle: always
  OBSERVED,   ///< obstacle added during execution (MotionWorld::addObstacle): always
  STORED,     ///< a component in its storage slot: while not installed and not handled
  INSTALLED,  ///< a component of the structure: while installed
};

/// One box of the world.
struct WorldObject
{
  WorldObjectKind kind = WorldObjectKind::WALL;
  int component = -1;  ///< STORED / INSTALLED: the component index
  std::string name;    ///< "wall north", "obstacle crate", "stored component n0_1", ...
  WorldBox box;
};

/// A component held by the robot. Convention: its box is centred `approach_standoff` ahead of
/// the base centre and rotated by `yaw` relative to the robot's heading; `yaw` is the relative
/// yaw it will have when installed from the chosen approach pose (component yaw - approach yaw),
/// held so from the grasp on (see carriedYaw()).
struct CarriedComponent
{
  int component = -1;  ///< -1: the robot carries nothing
  double yaw = 0.0;    ///< relative to the robot's heading
};

/// Which objects count in the following queries.
struct WorldScene
{
  const Word* installed = nullptr;  ///< the partial structure (nullptr: empty); must outlive use
  int handled = -1;                 ///< the component being retrieved / carried: never an obstacle
  CarriedComponent carried;
  bool stored = true;  ///< false: stored components never count (an optimistic world for proofs)
  /// Per component (size model().size()), or nullptr: nonzero when it has left its slot (its
  /// stored box does not count); must outlive use.
  const std::vector<char>* left_slot = nullptr;
  /// Where the structure stands: the installed components' boxes are moved by it (the goal's
  /// placement by default; edge evaluations always assume it).
  StructureOffset structure{};
};

/// FCL world of one goal. Threading rule: a MotionWorld holds one FCL manager and the robot's
/// query objects, so it is used by one thread at a time; give every thread its own world
/// (construction is cheap: one box per wall, obstacle and component twice).
class MotionWorld
{
 public:
  /// Builds the static geometry, the storage boxes and the installed-component boxes of every
  /// component (they count only when the scene says so).
  explicit MotionWorld(const AssemblyModel& model);
  ~MotionWorld();
  MotionWorld(const MotionWorld&) = delete;
  MotionWorld& operator=(const MotionWorld&) = delete;

  const AssemblyModel& model() const { return model_; }
  const std::vector<WorldObject>& objects() const { return objects_; }

  /// Adds an obstacle observed during execution (kind OBSERVED, named "observed obstacle ID").
  /// Returns its object index.
  int addObstacle(const ObstacleSpec& obstacle);

  /// Selects the structure state, the handled component, the carried component and where the
  /// structure stands (moving the installed boxes when that changed).
  void setScene(const WorldScene& scene);
  const WorldScene& scene() const { return scene_; }

  /// Grows the robot and the carried component by DRIVE_MARGIN in every robot query (drives
  /// between docking segments) or back to their true size.
  void setWide(bool wide) { wide_ = wide; }
  bool wide() const { return wide_; }
  /// With setWide(true): the margin is kept from the walls, the goal's obstacles and observed
  /// obstacles only; the structure and the storage count at true size (what a drive docks at
  /// and passes close to by design).
  void setWideFixedOnly(bool fixed_only) { wide_fixed_only_ = fixed_only; }
  bool wideFixedOnly() const { return wide_fixed_only_; }
  /// The robot and the carried component grown by `clearance` (m): with setWide(false) against
  /// the walls, the goal's obstacles and observed obstacles (true size against the rest); with
  /// setWide(true) and setWideFixedOnly(true) against the rest (the structure, the storage; the
  /// DRIVE_MARGIN is kept from walls and obstacles). 0: off. Set by the DrivePlanner that owns
  /// the world (DriveOptions::fixed_clearance).
  void setFixedClearance(double clearance);
  double fixedClearance() const { return fixed_clearance_; }
  /// Grows every robot query shape (the base and the carried component, at true size, wide or
  /// near) by `inflation` more on each side in the plane (m; 0, the default: as they are). A
  /// pose free so grown proves free every pose whose footprint points are all within
  /// `inflation` of where they are at that pose (DrivePlanner::motionFree's sweep check).
  /// Negative: shrunk (no side below 1 cm), how tests measure how deep a pose overlaps.
  void setInflation(double inflation) { inflation_ = inflation; }
  double inflation() const { return inflation_; }

  /// True when object `i` counts as an obstacle for the robot base in the current scene.
  bool counts(int i) const { return active_[i] != 0; }
  /// True when object `i` counts as an obstacle for the carried component in the current scene
  /// (not the components it joins, nor what is no higher than ManipulatorSpec::carry_height).
  bool countsForCarried(int i) const { return carried_active_[i] != 0; }
  /// True when object `i` is a wall or an obstacle (the goal's or observed): what the drive
  /// margin in its fixed-only mode, and the fixed clearance, are kept from.
  bool isFixed(int i) const { return fixed_[i] != 0; }

  /// True when the robot at `pose` (and what it carries) collides with no counted object.
  bool robotFree(const Pose2D& pose) const;
  /// The lowest-index object the robot (or what it carries) collides with at `pose`, or -1.
  /// `by_carried` (optional) tells whether only the carried component collides.
  int robotCollision(const Pose2D& pose, bool* by_carried = nullptr) const;
  /// The lowest-index counted object `box` collides with, or -1. Installed components count
  /// only with `with_structure`.
  int boxCollision(const WorldBox& box, bool with_structure) const;
  /// min(cap, distance from the robot's base box at `pose` to the nearest counted object); the
  /// carried component is not part of it. Cheap when the clearance is at least `cap`.
  double clearance(const Pose2D& pose, double cap) const;

  /// The robot's base box at `pose`.
  WorldBox robotBox(const Pose2D& pose) const;
  /// The carried component's box (unshrunk) when the robot stands at `pose`.
  WorldBox carriedBox(const Pose2D& pose, const CarriedComponent& carried) const;
  /// A component's box where it is installed (world), the structure at the goal's placement.
  WorldBox installedBox(int component) const;
  /// Largest distance of a point of the robot's footprint (with the scene's carried component)
  /// from the base centre: how far a unit of yaw moves the footprint.
  double footprintRadius() const;
  /// footprintRadius() carrying the largest component (for conservative cache invalidation).
  double maxFootprintRadius() const;

  /// The carried-component yaw for installing `component` from approach `approach`.
  static double carriedYaw(const AssemblyModel& model, int component, int approach);

 private:
  struct Impl;

  /// collide() for the robot base, or for the carried component, at `pose`.
  int robotHit(const Pose2D& pose, bool carried, bool first_only) const;
  /// The robot's query shapes.
  enum class Shape
  {
    EXACT,  ///< true size (the carried component shrunk by CARRY_MARGIN)
    WIDE,   ///< grown by DRIVE_MARGIN
    NEAR,   ///< grown by fixedClearance()
  };
  /// The lowest-index object among those `mask` marks that the robot's query shape `shape`
  /// (its base, or the carried component) collides with at `pose`, or -1.
  int robotHitWith(const Pose2D& pose, bool carried, Shape shape, const char* mask) const;
  void addObject(const WorldObject& object);
  /// Moves the installed components' boxes to the structure shifted by `offset`.
  void moveStructure(const StructureOffset& offset);
  void syncBroadphase();
  /// footprintRadius() computed (setScene() keeps it).
  double computeFootprintRadius() const;

  const AssemblyModel& model_;
  std::vector<WorldObject> objects_;
  WorldScene scene_;
  std::vector<char> active_;          ///< per object: counts for the robot base
  std::vector<char> carried_active_;  ///< per object: counts for the carried component
  std::vector<char> fixed_;           ///< per object: a wall or an obstacle (goal's or observed)
  bool wide_ = false;
  bool wide_fixed_only_ = false;
  double fixed_clearance_ = 0.0;
  double inflation_ = 0.0;
  StructureOffset structure_;  ///< where the installed boxes stand now
  std::unique_ptr<Impl> impl_;
};

}  // namespace asm_planner
