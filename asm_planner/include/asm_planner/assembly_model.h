/// @file assembly_model.h
/// The goal structure as indexed components with their world geometry: what the graph, the cost
/// models and the validator work on. Built once from a validated GoalSpec.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "asm_planner/goal.h"

namespace asm_planner
{
/// What a component is.
enum class ComponentKind
{
  NODE,
  BEAM
};

/// One component of the structure, indexed 0..n-1 (nodes first, in goal-file order, then beams).
struct Component
{
  int index = 0;
  std::string id;
  ComponentKind kind = ComponentKind::NODE;
  std::array<int, 2> ends{{-1, -1}};        ///< beams: component indices of the two end nodes
  std::array<double, 3> center{{0, 0, 0}};  ///< world frame
  double yaw = 0.0;                         ///< world frame; beams: along the axis a -> b
  std::array<double, 3> size{{0, 0, 0}};    ///< box edge lengths (length along yaw, width, height)
  Pose2D storage;                           ///< its storage slot (world)
  Pose2D pick;  ///< where the robot base stands to grasp it: `approach_standoff` from the slot
                ///< along the slot's +y axis (yaw + pi/2), facing the slot
  std::vector<Pose2D> approaches;  ///< where the robot base stands to install it (world)
};

/// A cell: a chordless cycle of 3 or 4 beams (the squares of a lattice).
struct Cell
{
  std::vector<int> beams;  ///< component indices
};

/// Indexed structure with adjacency, cells and approach poses.
///
/// Approach model: component c has K = `manipulator.approach_positions` approach poses at
/// distance `approach_standoff` from its centre, facing it, at bearings
/// `theta_k = yaw_c + phase + 2 pi k / K` with phase = pi/2 for beams (k = 0, 1: either side of
/// the beam) and pi/4 for nodes (the diagonals between a lattice node's beams).
class AssemblyModel
{
 public:
  /// Builds the model of a goal that parseGoal* accepted.
  explicit AssemblyModel(const GoalSpec& goal);

  const GoalSpec& goal() const { return goal_; }
  int size() const { return static_cast<int>(components_.size()); }
  int nodeCount() const { return node_count_; }
  int approachCount() const { return approach_count_; }
  const Component& component(int i) const { return components_[i]; }
  const std::vector<Component>& components() const { return components_; }
  /// Components touching component i (a beam touches its end nodes, a node its beams).
  const std::vector<int>& neighbours(int i) const { return neighbours_[i]; }
  const std::vector<Cell>& cells() const { return cells_; }
  /// Indices into cells() of the cells that beam i bounds (empty for nodes).
  const std::vector<int>& cellsOf(int i) const { return cells_of_[i]; }
  /// Component index of an id, or -1.
  int indexOf(const std::string& id) const;

 private:
  void findCells();

  GoalSpec goal_;
  std::vector<Component> components_;
  std::vector<std::vector<int>> neighbours_;
  std::vector<Cell> cells_;
  std::vector<std::vector<int>> cells_of_;
  int node_count_ = 0;
  int approach_count_ = 0;
};

/// Euclidean distance between the positions of two poses.
double distance(const Pose2D& a, const Pose2D& b);

}  // namespace asm_planner
