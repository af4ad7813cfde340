/// @file goal_structure.cpp
/// The structure model of goal_validate.cpp's checks (goal_structure.h).
#include "goal_structure.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asm_planner
{
namespace detail
{
using geometry::EPS;
using geometry::OrientedBox;
using geometry::Vec2;

double exitDistance(const Vec3& u, const Vec3& half)
{
  double e = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (std::fabs(u[k]) > 1e-12)
      e = std::min(e, half[k] / std::fabs(u[k]));
  return e;
}

StructureModel::StructureModel(const GoalSpec& goal) : goal_(goal), st_(goal.structure)
{
  for (std::size_t i = 0; i < st_.nodes.size(); ++i)
    node_index_.emplace(st_.nodes[i].id, static_cast<int>(i));
  for (std::size_t i = 0; i < st_.beams.size(); ++i)
    beam_index_.emplace(st_.beams[i].id, static_cast<int>(i));
}

int StructureModel::nodeIndex(const std::string& id) const
{
  auto it = node_index_.find(id);
  return it == node_index_.end() ? -1 : it->second;
}

BeamGeometry StructureModel::beam(const BeamSpec& spec) const
{
  BeamGeometry g;
  g.a = nodeIndex(spec.nodes[0]);
  g.b = nodeIndex(spec.nodes[1]);
  g.p0 = st_.nodes[g.a].position;
  g.p1 = st_.nodes[g.b].position;
  Vec3 d{};
  for (int k = 0; k < 3; ++k)
    d[k] = g.p1[k] - g.p0[k];
  g.length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (g.length <= EPS)
  {
    g.s0 = g.s1 = g.p0;
    return g;
  }
  Vec3 u{};
  for (int k = 0; k < 3; ++k)
    u[k] = d[k] / g.length;
  const Vec3 half{{0.5 * st_.node_size[0], 0.5 * st_.node_size[1], 0.5 * st_.node_size[2]}};
  const double e = exitDistance(u, half);
  g.free_length = g.length - 2.0 * e;
  for (int k = 0; k < 3; ++k)
  {
    g.s0[k] = g.p0[k] + e * u[k];
    g.s1[k] = g.p1[k] - e * u[k];
  }
  return g;
}

std::vector<std::pair<std::string, OrientedBox>> StructureModel::placedFootprints() const
{
  std::vector<std::pair<std::string, OrientedBox>> out;
  const Pose2D& t = goal_.placement;
  for (const NodeSpec& n : st_.nodes)
    out.emplace_back(n.id, OrientedBox{geometry::transform(t, {n.position[0], n.position[1]}),
                                       {0.5 * st_.node_size[0], 0.5 * st_.node_size[1]},
                                       t.yaw});
  const double w = st_.beam_section[0];
  for (const BeamSpec& b : st_.beams)
  {
    const BeamGeometry g = beam(b);
    const Vec2 a{g.s0[0], g.s0[1]};
    const Vec2 c{g.s1[0], g.s1[1]};
    const double len = geometry::norm(c - a);
    const double yaw = len > EPS ? std::atan2(c.y - a.y, c.x - a.x) : 0.0;
    out.emplace_back(b.id, OrientedBox{geometry::transform(t, 0.5 * (a + c)),
                                       {0.5 * std::max(len, w), 0.5 * w},
                                       t.yaw + yaw});
  }
  return out;
}

bool StructureModel::storedFootprint(const std::string& id, const Pose2D& pose,
                                     OrientedBox& box) const
{
  box.center = {pose.x, pose.y};
  box.yaw = pose.yaw;
  if (nodeIndex(id) >= 0)
  {
    box.half = {0.5 * st_.node_size[0], 0.5 * st_.node_size[1]};
    return true;
  }
  auto it = beam_index_.find(id);
  if (it == beam_index_.end())
    return false;
  const double len = std::max(beam(st_.beams[it->second]).length - st_.node_size[0], 1e-3);
  box.half = {0.5 * len, 0.5 * st_.beam_section[0]};
  return true;
}

std::vector<std::pair<int, int>> sweepPairs(const std::vector<Rect>& boxes)
{
  std::vector<int> order(boxes.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return boxes[a].min[0] < boxes[b].min[0]; });
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    const Rect& a = boxes[order[k]];
    for (std::size_t m = k + 1; m < order.size() && boxes[order[m]].min[0] <= a.max[0]; ++m)
    {
      const Rect& b = boxes[order[m]];
      if (b.min[1] <= a.max[1] && a.min[1] <= b.max[1])
        pairs.emplace_back(std::min(order[k], order[m]), std::max(order[k], order[m]));
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const std::pair<int, int>& p, const std::pair<int, int>& q)
            { return std::make_pair(p.second, p.first) < std::make_pair(q.second, q.first); });
  return pairs;
}

bool segmentThroughBox(const Vec3& p0, const Vec3& p1, const Vec3& c, const Vec3& g)
{
  double t0 = 0.0;
  double t1 = 1.0;
  for (int k = 0; k < 3; ++k)
  {
    const double d = p1[k] - p0[k];
    const double lo = c[k] - g[k] + EPS;
    const double hi = c[k] + g[k] - EPS;
    if (std::fabs(d) < 1e-12)
    {
      if (p0[k] <= lo || p0[k] >= hi)
        return false;
      continue;
    }
    double ta = (lo - p0[k]) / d;
    double tb = (hi - p0[k]) / d;
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1)
      return false;
  }
  return true;
}

}  // namespace detail
}  // namespace asm_planner
