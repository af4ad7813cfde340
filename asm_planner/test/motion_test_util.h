/// @file motion_test_util.h
/// Test helpers of the motion evaluator's and the drive planner's tests: a lattice goal with its
/// storage laid out in two rows, obstacle boxes, an independent dense re-check of a path.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/drive_planner.h"
#include "asm_planner/motion_world.h"
#include "asm_planner/state_table.h"
#include "lattice_goal.h"

namespace asm_planner
{
namespace test
{
/// Re-lays a goal's storage in two rows along the south and north walls, every pick pose facing
/// open floor, the room widened to fit: the coordinates the motion tests use do not depend on the
/// lattice generator's storage layout.
inline void spreadStorage(GoalSpec& g)
{
  const AssemblyModel model(g);
  const double gap = 0.3, aisle = 1.0, strip = 2.0;
  double total = 0.0;
  for (const Component& c : model.components())
    total += c.size[0] + gap;
  double acc = 0.0, len[2] = {0.0, 0.0};
  std::vector<int> row(model.size());
  for (const Component& c : model.components())
  {
    row[c.index] = acc + 0.5 * (c.size[0] + gap) > 0.5 * total ? 1 : 0;
    acc += c.size[0] + gap;
    len[row[c.index]] += c.size[0] + gap;
  }
  Rect& b = g.environment.bounds;
  const double old_w = b.max[0] - b.min[0];
  const double w = std::max(old_w, std::max(len[0], len[1]) + 2 * aisle);
  const double dx = 0.5 * (w - old_w);
  b.max[0] = b.min[0] + w;
  b.max[1] += strip;
  g.placement.x += dx;
  g.manipulator.start.x += dx;
  for (ObstacleSpec& o : g.environment.obstacles)
    o.center[0] += dx;
  g.environment.storage.area = b;
  g.crane.workspace = b;
  double cursor[2] = {0.5 * (w - len[0]), 0.5 * (w - len[1])};
  g.environment.storage.slots.clear();
  for (const Component& c : model.components())
  {
    const int r = row[c.index];
    const double x = cursor[r] + 0.5 * (c.size[0] + gap);
    cursor[r] += c.size[0] + gap;
    g.environment.storage.slots.push_back(
        {c.id, r == 0 ? Pose2D{x, b.min[1] + 0.25, 0.0} : Pose2D{x, b.max[1] - 0.25, M_PI}});
  }
}

/// The W x H lattice goal with its storage spread (spreadStorage).
/// The state with the components `ids` installed.
inline std::vector<Word> state(const AssemblyModel& m, const std::vector<std::string>& ids)
{
  std::vector<Word> s((m.size() + 63) / 64, 0);
  for (const std::string& id : ids)
  {
    EXPECT_GE(m.indexOf(id), 0) << id;
    setBit(s.data(), m.indexOf(id));
  }
  return s;
}

inline GoalSpec lattice(int w, int h)
{
  GoalSpec g = test::latticeGoal(w, h);
  spreadStorage(g);
  return g;
}

/// An obstacle box of size sx x sy centred at (x, y).
inline ObstacleSpec box(const std::string& id, double x, double y, double sx, double sy)
{
  ObstacleSpec o;
  o.id = id;
  o.center = {{x, y}};
  o.size = {{sx, sy}};
  return o;
}

/// Calls f(pose) at every 5 mm of footprint motion along a path under the skid-steer Goto
/// contract (SegmentMotion: turn onto the segment, drive, turn), the start included; stops
/// when f returns false. Returns whether f returned true everywhere.
template <typename F>
bool forEachPoseDense(const MotionWorld& world, const std::vector<Pose2D>& path, F f)
{
  const double r = world.footprintRadius();
  if (!path.empty() && !f(path.front()))
    return false;
  for (std::size_t i = 1; i < path.size(); ++i)
  {
    const SegmentMotion m = segmentMotion(path[i - 1], path[i], DriveOptions().max_reverse);
    const Pose2D& a = path[i - 1];
    const Pose2D& b = path[i];
    const Pose2D phases[4] = {a, {a.x, a.y, a.yaw + m.turn_start}, {b.x, b.y, m.heading}, b};
    for (int ph = 0; ph < 3; ++ph)
    {
      const Pose2D& p0 = phases[ph];
      const Pose2D& p1 = phases[ph + 1];
      const double dyaw = std::remainder(p1.yaw - p0.yaw, 2 * M_PI);
      const int n = 1 + static_cast<int>(
                            (std::hypot(p1.x - p0.x, p1.y - p0.y) + r * std::fabs(dyaw)) / 0.005);
      for (int k = 1; k <= n; ++k)
      {
        const double t = static_cast<double>(k) / n;
        if (!f(Pose2D{p0.x + t * (p1.x - p0.x), p0.y + t * (p1.y - p0.y), p0.yaw + t * dyaw}))
          return false;
      }
    }
  }
  return true;
}

/// Independent dense re-check of a path: every 5 mm of footprint motion.
inline bool pathFreeDense(MotionWorld& world, const std::vector<Pose2D>& path)
{
  return forEachPoseDense(world, path, [&world](const Pose2D& p) { return world.robotFree(p); });
}

}  // namespace test
}  // namespace asm_planner
