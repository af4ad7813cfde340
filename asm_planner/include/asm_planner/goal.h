/// @file goal.h
/// Everything a user hands the system, as read from a goal file (see asm_planner/README.md for
/// the YAML schema). Units are SI: metres, radians, seconds. Plain data, no behaviour.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace asm_planner
{
/// A planar pose (x, y, yaw) in the frame named by its owner.
struct Pose2D
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// A translation of the structure in `world` (m) from the goal's placement: where a
/// RepositionStructure left it (the crane holds it shifted by the closing joint's misalignment,
/// and it stays there).
struct StructureOffset
{
  double dx = 0.0;
  double dy = 0.0;

  bool operator==(const StructureOffset& o) const { return dx == o.dx && dy == o.dy; }
  bool operator!=(const StructureOffset& o) const { return !(*this == o); }
};

/// An axis-aligned rectangle in the world frame.
struct Rect
{
  std::array<double, 2> min{{0.0, 0.0}};
  std::array<double, 2> max{{0.0, 0.0}};
};

/// A node of the lattice: a box of `StructureSpec::node_size` centred at `position`.
struct NodeSpec
{
  std::string id;
  std::array<double, 3> position{{0.0, 0.0, 0.0}};  ///< structure frame
  int line = 0;                                     ///< 1-based line in the goal file (0: unknown)
};

/// A beam between two nodes, with the cross-section `StructureSpec::beam_section`.
struct BeamSpec
{
  std::string id;
  std::array<std::string, 2> nodes;
  int line = 0;
};

/// The goal structure, in its own frame (`structure`).
struct StructureSpec
{
  std::array<double, 3> node_size{{0.3, 0.3, 0.3}};  ///< box edge lengths of every node
  std::array<double, 2> beam_section{{0.1, 0.1}};    ///< beam width and height
  std::vector<NodeSpec> nodes;
  std::vector<BeamSpec> beams;
};

/// A static box obstacle on the floor.
struct ObstacleSpec
{
  std::string id;
  std::array<double, 2> center{{0.0, 0.0}};  ///< world frame
  std::array<double, 2> size{{0.0, 0.0}};    ///< edge lengths before rotation
  double yaw = 0.0;
  double height = 1.0;
};

/// Where one component waits before it is retrieved.
struct StorageSlotSpec
{
  std::string component;
  Pose2D pose;  ///< world frame
};

/// The component storage area and its slots (one per component).
struct StorageSpec
{
  Rect area;
  std::vector<StorageSlotSpec> slots;
};

/// The room: walls along `bounds`, obstacles, storage.
struct EnvironmentSpec
{
  Rect bounds;                  ///< inner faces of the walls
  double wall_thickness = 0.2;  ///< walls stand just outside `bounds`
  double wall_height = 2.0;
  std::vector<ObstacleSpec> obstacles;
  StorageSpec storage;
};

/// The skid-steer mobile manipulator (defaults like an ATRV-2).
struct ManipulatorSpec
{
  std::array<double, 2> footprint{{1.0, 0.8}};  ///< length (along heading), width
  double reach = 1.2;              ///< max distance from the base centre to a grasp/install point
  double approach_standoff = 1.0;  ///< base-centre distance from the component when installing
  int approach_positions = 2;      ///< discrete approach positions per component (extended graph)
  double max_speed = 0.5;          ///< m/s, for time estimates
  /// Height of a carried component's underside while the robot drives with it (m): the arm
  /// lifts it after the grasp and lowers it onto its place at the approach pose, so it passes
  /// over anything whose top is no higher (the structure, the storage, low obstacles). 0 (the
  /// default, the paper's model): carried at its installed height and counted as reaching
  /// down to the floor.
  double carry_height = 0.0;
  Pose2D start;  ///< where the robot stands before the first step (world)
};

/// The overhead crane that braces and repositions the partial structure.
struct CraneSpec
{
  Rect workspace;               ///< where the hook can reach (world)
  double max_reposition = 0.5;  ///< largest translation of the structure while braced (m)
};

/// Planner options a goal file may set (each also a CLI flag).
struct PlannerOptionsSpec
{
  std::string graph = "extended";             ///< "base" or "extended"
  std::string search = "lazy";                ///< "lazy" or "eager" (motion-evaluated search)
  std::string internal_rule = "unreachable";  ///< "unreachable", "closed_cell" or "none"
  unsigned seed = 0;
  double manipulation_cost = 2.0;  ///< constant cost per installation (metres-equivalent)
  double time_limit = 60.0;        ///< seconds
};

/// A whole goal file.
struct GoalSpec
{
  std::string name;
  std::string source;  ///< file the goal was read from ("<string>" when parsed from text)
  StructureSpec structure;
  Pose2D placement;  ///< pose of the `structure` frame in `world`
  EnvironmentSpec environment;
  ManipulatorSpec manipulator;
  CraneSpec crane;
  PlannerOptionsSpec planner;
};

}  // namespace asm_planner
