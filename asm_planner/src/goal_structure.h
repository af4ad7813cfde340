/// @file goal_structure.h
/// The structure model of goal_validate.cpp's cross-field checks: beams resolved against their
/// nodes, component footprints after placement and in storage, and the geometric helpers of
/// the overlap checks (internal header).
#pragma once

#include <array>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "asm_planner/goal.h"
#include "geometry2d.h"

namespace asm_planner
{
namespace detail
{
using Vec3 = std::array<double, 3>;

/// Distance from the centre of a box of half extents `half` to its surface along unit `u`.
double exitDistance(const Vec3& u, const Vec3& half);

/// A beam resolved against its nodes: the part of its axis outside both node boxes.
struct BeamGeometry
{
  int a = -1;  ///< node indices
  int b = -1;
  Vec3 p0{}, p1{};      ///< node centres
  Vec3 s0{}, s1{};      ///< ends of the free span
  double length = 0.0;  ///< centre to centre
  double free_length = 0.0;
};

/// Everything the cross-field checks derive from a structure whose ids and references are sane.
class StructureModel
{
 public:
  explicit StructureModel(const GoalSpec& goal);

  /// Index of node `id`, or -1.
  int nodeIndex(const std::string& id) const;

  /// Beam `spec` resolved against its nodes (which must exist).
  BeamGeometry beam(const BeamSpec& spec) const;

  /// Top-view footprints of every component after placement: nodes first, then beams.
  std::vector<std::pair<std::string, geometry::OrientedBox>> placedFootprints() const;

  /// Footprint of component `id` lying in storage at `pose` (beams along the slot's yaw, with
  /// the same length as the assembly model gives them); false for an unknown id.
  bool storedFootprint(const std::string& id, const Pose2D& pose, geometry::OrientedBox& box) const;

 private:
  const GoalSpec& goal_;
  const StructureSpec& st_;
  std::unordered_map<std::string, int> node_index_;
  std::unordered_map<std::string, int> beam_index_;
};

/// Index pairs (i < j) whose boxes touch or overlap, sorted by (j, i); a sweep along x keeps big
/// goals fast.
std::vector<std::pair<int, int>> sweepPairs(const std::vector<Rect>& boxes);

/// True when segment p0-p1 passes through the open box centre c, half extents g.
bool segmentThroughBox(const Vec3& p0, const Vec3& p1, const Vec3& c, const Vec3& g);

}  // namespace detail
}  // namespace asm_planner
