/// @file reachability_internal.h
/// The searches of checkInstallable() (reachability.h) that live in their own files (internal).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "asm_planner/motion_world.h"
#include "asm_planner/reachability.h"

namespace asm_planner
{
namespace reachability_detail
{
/// A state budget shared by the searches of one checkInstallable() call.
struct Budget
{
  uint64_t limit = 0;  ///< stop once the state counter reaches this (0: never)
  bool exhausted = false;

  /// True (and exhausted from then on) once `states` has reached the limit.
  bool spent(uint64_t states)
  {
    exhausted = exhausted || (limit > 0 && states >= limit);
    return exhausted;
  }
};

/// The skid-steer lattice search: the robot (the world's scene says what it carries) from `from`
/// to `to` by turns in place between 16 headings and straight drives along them, on a lattice
/// whose origin is `from`.
class LatticeSearch
{
 public:
  LatticeSearch(MotionWorld& world, const ReachabilityOptions& options)
      : world_(world), opt_(options)
  {
  }

  /// `path` (when found): the lattice poses from `from` to `to`, both included.
  bool connects(const Pose2D& from, const Pose2D& to, uint64_t& states, std::vector<Pose2D>& path);

 private:
  static constexpr int HEADINGS = 16;
  /// The lattice vector of each heading (counter-clockwise from +x).
  static constexpr int STEP[HEADINGS][2] = {{1, 0},  {2, 1},  {1, 1},  {1, 2},   {0, 1},   {-1, 2},
                                            {-1, 1}, {-2, 1}, {-1, 0}, {-2, -1}, {-1, -1}, {-1, -2},
                                            {0, -1}, {1, -2}, {1, -1}, {2, -1}};
  /// Largest yaw step of a turn's sweep check (rad).
  static constexpr double SWEEP_STEP = 0.02;

  static double yawOf(int h) { return std::atan2(STEP[h][1], STEP[h][0]); }
  static double sq(double v) { return v * v; }
  static int nearestHeading(double yaw)
  {
    int best = 0;
    for (int h = 1; h < HEADINGS; ++h)
      if (std::fabs(std::remainder(yaw - yawOf(h), 2.0 * M_PI)) <
          std::fabs(std::remainder(yaw - yawOf(best), 2.0 * M_PI)))
        best = h;
    return best;
  }
  static int headingGap(int a, int b)
  {
    const int d = std::abs(a - b) % HEADINGS;
    return std::min(d, HEADINGS - d);
  }

  bool inside(int i, int j) const { return i >= i0_ && i < i0_ + nx_ && j >= j0_ && j < j0_ + ny_; }
  std::size_t index(int i, int j, int h) const
  {
    return (static_cast<std::size_t>(j - j0_) * nx_ + (i - i0_)) * HEADINGS + h;
  }
  /// The inverse of index().
  void cellOf(std::size_t v, int& i, int& j, int& h) const
  {
    h = static_cast<int>(v % HEADINGS);
    i = static_cast<int>((v / HEADINGS) % nx_) + i0_;
    j = static_cast<int>(v / HEADINGS / nx_) + j0_;
  }
  Pose2D poseOf(int i, int j, int h) const
  {
    return {from_.x + i * opt_.resolution, from_.y + j * opt_.resolution, yawOf(h)};
  }

  /// The drive planner's policy: DRIVE_MARGIN from walls and obstacles, but near the ends.
  bool free(const Pose2D& p)
  {
    ++*states_;
    const Rect& room = world_.model().goal().environment.bounds;
    if (p.x < room.min[0] || p.x > room.max[0] || p.y < room.min[1] || p.y > room.max[1])
      return false;
    const double d2 = opt_.dock_distance * opt_.dock_distance;
    const bool near_end =
        sq(p.x - from_.x) + sq(p.y - from_.y) <= d2 || sq(p.x - to_.x) + sq(p.y - to_.y) <= d2;
    world_.setWide(!near_end);
    world_.setWideFixedOnly(!near_end && !opt_.margin_everywhere);
    return world_.robotFree(p);
  }
  bool sweepFree(const Pose2D& at, double yaw0, double yaw1)
  {
    const double d = std::remainder(yaw1 - yaw0, 2.0 * M_PI);
    const int n = static_cast<int>(std::ceil(std::fabs(d) / SWEEP_STEP));
    for (int k = 1; k < n; ++k)
      if (!free({at.x, at.y, yaw0 + d * k / n}))
        return false;
    return true;
  }
  bool stateFree(int i, int j, int h)
  {
    uint8_t& c = pose_[index(i, j, h)];
    if (!c)
      c = free(poseOf(i, j, h)) ? 1 : 2;
    return c == 1;
  }
  /// The middle of a straight step (a step is at most sqrt(5) cells).
  bool midFree(int i, int j, int ni, int nj, int h)
  {
    const Pose2D a = poseOf(i, j, h);
    const Pose2D b = poseOf(ni, nj, h);
    return free({0.5 * (a.x + b.x), 0.5 * (a.y + b.y), a.yaw});
  }
  /// The turn in place between neighbouring headings, cached under the lower one.
  bool turnFree(int i, int j, int h, int nh)
  {
    const int low = (nh == (h + 1) % HEADINGS) ? h : nh;
    uint8_t& c = turn_[index(i, j, low)];
    if (!c)
      c = sweepFree(poseOf(i, j, low), yawOf(low), yawOf((low + 1) % HEADINGS)) ? 1 : 2;
    return c == 1;
  }

  MotionWorld& world_;
  ReachabilityOptions opt_;
  Pose2D from_, to_;
  int i0_ = 0, j0_ = 0, nx_ = 0, ny_ = 0;
  std::vector<uint8_t> pose_, turn_;  // per lattice pose: 0 unknown, 1 free, 2 not
  uint64_t* states_ = nullptr;

 public:
  Budget budget_;
  /// At most this many changes between driving forwards and backwards (-1: any number). A path
  /// that sidesteps by many short moves back and forth (crabbing) is not one a base follows.
  int max_reversals_ = -1;
};

}  // namespace reachability_detail
}  // namespace asm_planner
