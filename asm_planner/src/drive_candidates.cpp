/// @file drive_candidates.cpp
/// The drive planner's deterministic stages before sampling: the fixed candidate paths and
/// detours round the structure (DrivePlanner::candidatePath), and the grid connectivity
/// pre-check (DrivePlanner::connected).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "asm_planner/drive_planner.h"

namespace asm_planner
{
namespace
{
constexpr double DETOUR_MARGIN = 0.2;  // detour corners: this far beyond the footprint radius
}  // namespace

bool DrivePlanner::connected(const Pose2D& a, const Pose2D& b) const
{
  // Necessary condition for a path: the centres of the robot's inscribed disc, shrunk by half a
  // cell diagonal so that the grid over-approximates the free space, connect a to b.
  const double res = options_.grid_resolution;
  const ManipulatorSpec& m = world_.model().goal().manipulator;
  const double r = 0.5 * std::min(m.footprint[0], m.footprint[1]) - res * M_SQRT1_2;
  if (res <= 0.0 || r <= 0.0)
    return true;
  const Rect& room = world_.model().goal().environment.bounds;
  const int nx = std::max(1, static_cast<int>(std::ceil((room.max[0] - room.min[0]) / res)));
  const int ny = std::max(1, static_cast<int>(std::ceil((room.max[1] - room.min[1]) / res)));
  std::vector<uint8_t> cell(static_cast<std::size_t>(nx) * ny, 0);  // 1 blocked, 2 reached
  auto clampIndex = [](double v, int n)
  { return std::clamp(static_cast<int>(std::floor(v)), 0, n - 1); };
  for (std::size_t i = 0; i < world_.objects().size(); ++i)
  {
    if (!world_.counts(static_cast<int>(i)))
      continue;
    const WorldBox& box = world_.objects()[i].box;
    const double c = std::cos(box.yaw);
    const double s = std::sin(box.yaw);
    const double hx = 0.5 * box.length;
    const double hy = 0.5 * box.width;
    const double ex = std::fabs(c) * hx + std::fabs(s) * hy + r;
    const double ey = std::fabs(s) * hx + std::fabs(c) * hy + r;
    const int i0 = clampIndex((box.x - ex - room.min[0]) / res, nx);
    const int i1 = clampIndex((box.x + ex - room.min[0]) / res, nx);
    const int j0 = clampIndex((box.y - ey - room.min[1]) / res, ny);
    const int j1 = clampIndex((box.y + ey - room.min[1]) / res, ny);
    for (int j = j0; j <= j1; ++j)
    {
      for (int k = i0; k <= i1; ++k)
      {
        const double px = room.min[0] + (k + 0.5) * res - box.x;
        const double py = room.min[1] + (j + 0.5) * res - box.y;
        const double u = std::max(0.0, std::fabs(c * px + s * py) - hx);
        const double v = std::max(0.0, std::fabs(-s * px + c * py) - hy);
        if (u * u + v * v < r * r)
          cell[static_cast<std::size_t>(j) * nx + k] = 1;
      }
    }
  }
  const int si = clampIndex((a.x - room.min[0]) / res, nx);
  const int sj = clampIndex((a.y - room.min[1]) / res, ny);
  const int gi = clampIndex((b.x - room.min[0]) / res, nx);
  const int gj = clampIndex((b.y - room.min[1]) / res, ny);
  const std::size_t goal = static_cast<std::size_t>(gj) * nx + gi;
  std::vector<std::size_t> open{static_cast<std::size_t>(sj) * nx + si};
  cell[open.back()] = 2;
  while (!open.empty())
  {
    const std::size_t at = open.back();
    open.pop_back();
    if (at == goal)
      return true;
    const int i = static_cast<int>(at % nx);
    const int j = static_cast<int>(at / nx);
    for (int dj = -1; dj <= 1; ++dj)
    {
      for (int di = -1; di <= 1; ++di)
      {
        const int ni = i + di;
        const int nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= nx || nj >= ny)
          continue;
        uint8_t& n = cell[static_cast<std::size_t>(nj) * nx + ni];
        if (n == 0)
        {
          n = 2;
          open.push_back(static_cast<std::size_t>(nj) * nx + ni);
        }
      }
    }
  }
  return false;
}

std::vector<Pose2D> DrivePlanner::candidatePath(const Pose2D& start, const Pose2D& goal,
                                                bool detours) const
{
  // Fixed candidates (!detours): direct; back out of the start / approach the goal straight
  // along their headings (by approach_standoff); turn in place first / last.
  const double d = world_.model().goal().manipulator.approach_standoff;
  std::vector<Pose2D> pool = {
      start,
      goal,
      {start.x - d * std::cos(start.yaw), start.y - d * std::sin(start.yaw), start.yaw},
      {goal.x - d * std::cos(goal.yaw), goal.y - d * std::sin(goal.yaw), goal.yaw},
      {start.x, start.y, goal.yaw},
      {goal.x, goal.y, start.yaw}};
  std::vector<std::vector<int>> candidates;
  if (!detours)
    candidates = {{0, 1}, {0, 2, 1}, {0, 3, 1}, {0, 2, 3, 1}, {0, 4, 1}, {0, 5, 1}};
  // Detours round the installed structure: via one corner, or two adjacent corners, of its
  // bounds grown by the footprint radius, shortest first.
  bool any = false;
  Rect r;
  for (std::size_t i = 0; detours && i < world_.objects().size(); ++i)
  {
    const WorldObject& o = world_.objects()[i];
    if (o.kind != WorldObjectKind::INSTALLED || !world_.counts(static_cast<int>(i)))
      continue;
    const double ex = 0.5 * (std::fabs(std::cos(o.box.yaw)) * o.box.length +
                             std::fabs(std::sin(o.box.yaw)) * o.box.width);
    const double ey = 0.5 * (std::fabs(std::sin(o.box.yaw)) * o.box.length +
                             std::fabs(std::cos(o.box.yaw)) * o.box.width);
    r.min = any ? std::array<double, 2>{{std::min(r.min[0], o.box.x - ex),
                                         std::min(r.min[1], o.box.y - ey)}}
                : std::array<double, 2>{{o.box.x - ex, o.box.y - ey}};
    r.max = any ? std::array<double, 2>{{std::max(r.max[0], o.box.x + ex),
                                         std::max(r.max[1], o.box.y + ey)}}
                : std::array<double, 2>{{o.box.x + ex, o.box.y + ey}};
    any = true;
  }
  if (any)
  {
    const double grow = world_.footprintRadius() + DETOUR_MARGIN;
    const double xs[4] = {r.min[0] - grow, r.max[0] + grow, r.max[0] + grow, r.min[0] - grow};
    const double ys[4] = {r.min[1] - grow, r.min[1] - grow, r.max[1] + grow, r.max[1] + grow};
    for (int k = 0; k < 4; ++k)
      pool.push_back({xs[k], ys[k], std::atan2(goal.y - ys[k], goal.x - xs[k])});
    std::vector<std::vector<int>> detours;
    for (const std::vector<int>& head : {std::vector<int>{0}, std::vector<int>{0, 2}})
    {
      for (const std::vector<int>& tail : {std::vector<int>{1}, std::vector<int>{3, 1}})
      {
        for (int k = 0; k < 4; ++k)
        {
          for (int k2 : {-1, (k + 1) % 4, (k + 3) % 4})
          {
            std::vector<int> c = head;
            c.push_back(6 + k);
            if (k2 >= 0)
              c.push_back(6 + k2);
            c.insert(c.end(), tail.begin(), tail.end());
            detours.push_back(c);
          }
        }
      }
    }
    auto length = [&pool](const std::vector<int>& c)
    {
      double l = 0.0;
      for (std::size_t k = 1; k < c.size(); ++k)
        l += distance(pool[c[k - 1]], pool[c[k]]);
      return l;
    };
    std::stable_sort(detours.begin(), detours.end(),
                     [&](const std::vector<int>& x, const std::vector<int>& y)
                     { return length(x) < length(y); });
    candidates.insert(candidates.end(), detours.begin(), detours.end());
  }
  std::vector<int8_t> memo(pool.size() * pool.size(), -1);  // segment: -1 unknown, 0/1
  for (const std::vector<int>& c : candidates)
  {
    bool ok = true;
    for (std::size_t k = 1; k < c.size() && ok; ++k)
    {
      int8_t& m = memo[c[k - 1] * pool.size() + c[k]];
      if (m < 0)
        m = poseFree(pool[c[k]]) && motionFree(pool[c[k - 1]], pool[c[k]]) ? 1 : 0;
      ok = m == 1;
    }
    if (!ok)
      continue;
    std::vector<Pose2D> path;
    for (int i : c)
      path.push_back(pool[i]);
    return path;
  }
  return {};
}

}  // namespace asm_planner
