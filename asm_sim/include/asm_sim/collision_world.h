/// @file collision_world.h
/// A Bullet collision world of upright boxes (no dynamics: every body is kinematic and moved by
/// the simulator, which keeps it deterministic). Bullet stays behind this interface.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "asm_sim/sim_types.h"

namespace asm_sim
{
/// Collision groups (bit masks).
enum CollisionGroup : int
{
  GROUP_STATIC = 1,     ///< floor, walls, obstacles
  GROUP_COMPONENT = 2,  ///< components not held by the robot
  GROUP_ROBOT = 4,      ///< the base and the carried component
  GROUP_OCCLUDER = 8,   ///< marker occluders: seen by rays only
  GROUP_ALL = 15,
};

/// Box world over btCollisionWorld (single precision).
class CollisionWorld
{
 public:
  /// An empty world.
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Adds a box of edge lengths `size` centred at `pose`, in `group`; returns its id.
  int addBox(const std::string& name, const std::array<double, 3>& size, const BodyPose& pose,
             int group);
  /// Removes a body (its id is never reused).
  void remove(int id);
  /// True while body `id` is in the world.
  bool exists(int id) const;
  /// Moves a body (kinematically).
  void setPose(int id, const BodyPose& pose);
  /// Moves a body to another collision group (e.g. a component the robot picks up).
  void setGroup(int id, int group);
  /// Pose, edge lengths, name and group of a body.
  BodyPose pose(int id) const;
  const std::array<double, 3>& size(int id) const;
  const std::string& name(int id) const;
  int group(int id) const;

  /// Ids of the bodies of `mask` that a box (`size`, `pose`) penetrates deeper than
  /// `tolerance` (m), `ignore` left out; ascending.
  std::vector<int> overlaps(const std::array<double, 3>& size, const BodyPose& pose, int mask,
                            const std::vector<int>& ignore, double tolerance = 1e-3) const;
  /// The first body of `mask` on the segment from -> to (`ignore` left out), or -1;
  /// `fraction` (optional) gets where along the segment it was hit.
  int rayTest(const std::array<double, 3>& from, const std::array<double, 3>& to, int mask,
              const std::vector<int>& ignore, double* fraction = nullptr) const;
  /// Number of live bodies.
  int bodyCount() const;
  /// Ids of the live bodies, ascending.
  std::vector<int> bodies() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asm_sim
