// DrivePlanner::latticePath(): the skid-steer lattice search of the reachability check as the
// drive planner's last resort (see DriveOptions::lattice_states).
#include <algorithm>
#include <cmath>

#include "asm_planner/drive_planner.h"
#include "reachability_internal.h"

namespace asm_planner
{
namespace
{
constexpr double LATTICE_RESOLUTION = 0.05;  // m
// Near their ends the lattice's paths keep this from walls and obstacles (m): a turn checked
// every few centimetres of sweep could clip a corner between two checks by a millimetre or two.
constexpr double LATTICE_CLEARANCE = 0.02;
constexpr double SAME = 1e-9;
/// The lattice's paths change between driving forwards and backwards at most this often: the
/// drives RRTConnect misses are mostly ones that only crabbing makes (a long component held
/// across a lane, sidestepped by dozens of short moves back and forth), which the lattice
/// finds and a base does not follow.
constexpr int LATTICE_MAX_REVERSALS = 2;
/// nearObserved() samples a motion this often (m of footprint travel).
constexpr double NEAR_STEP = 0.1;

bool samePlace(const Pose2D& a, const Pose2D& b)
{
  return std::fabs(a.x - b.x) < SAME && std::fabs(a.y - b.y) < SAME;
}
}  // namespace

std::vector<Pose2D> DrivePlanner::latticePath(const Pose2D& start, const Pose2D& goal)
{
  if (!options_.skid_steer || options_.lattice_states == 0)
    return {};
  ReachabilityOptions o;
  o.model = ReachabilityModel::SKID_STEER;
  o.resolution = LATTICE_RESOLUTION;
  o.dock_distance = options_.margin_exempt_radius;
  // The margin from everything between the drive's ends, as the preferred drives keep it (the
  // lattice's drives are as tight as its geometry allows, and a base that drifts a few
  // centimetres was BLOCKED on them at the structure again and again), even without
  // drive_margin.
  o.margin_everywhere = true;
  const bool wide = world_.wide();
  const bool fixed_only = world_.wideFixedOnly();
  const double clearance = world_.fixedClearance();
  world_.setFixedClearance(std::max(clearance, LATTICE_CLEARANCE));
  reachability_detail::LatticeSearch search(world_, o);
  search.budget_.limit = options_.lattice_states;
  search.max_reversals_ = LATTICE_MAX_REVERSALS;
  uint64_t states = 0;
  std::vector<Pose2D> lattice;
  const bool found = search.connects(start, goal, states, lattice);
  world_.setWide(wide);
  world_.setWideFixedOnly(fixed_only);
  world_.setFixedClearance(clearance);
  // start, the lattice poses (the first at start's place), goal (off the lattice by at most
  // half a cell diagonal).
  if (!found || lattice.size() < 3)
    return {};
  lattice.pop_back();
  // The lattice poses at the last lattice place stand at the goal's place instead: the last
  // straight run then drives to it directly (a degree or two off its heading) instead of
  // ending with a hop of a few centimetres that would need a turn in place towards it.
  const Pose2D end = lattice.back();
  for (std::size_t k = lattice.size(); k-- > 1 && samePlace(lattice[k], end);)
  {
    lattice[k].x = goal.x;
    lattice[k].y = goal.y;
  }
  // Waypoints: a straight run of steps along one heading (in one direction) is one segment,
  // driven backwards ones at most max_reverse long; turns in place are merged while they turn
  // one way by less than half a turn (a waypoint segment turns the shorter way).
  enum class Kind
  {
    NONE,
    TURN,
    FORWARD,
    BACKWARD
  };
  std::vector<Pose2D> path{lattice.front()};
  Kind last = Kind::NONE;
  double turned = 0.0;  // the merged turn so far (signed)
  Pose2D run_start = lattice.front();
  for (std::size_t k = 1; k < lattice.size(); ++k)
  {
    const Pose2D& a = lattice[k - 1];
    const Pose2D& b = lattice[k];
    Kind kind = Kind::TURN;
    double turn = 0.0;
    if (samePlace(a, b))
      turn = std::remainder(b.yaw - a.yaw, 2.0 * M_PI);
    else
      kind = (b.x - a.x) * std::cos(a.yaw) + (b.y - a.y) * std::sin(a.yaw) > 0.0 ? Kind::FORWARD
                                                                                 : Kind::BACKWARD;
    bool merge = kind == last;
    if (merge && kind == Kind::TURN)
      merge = turn * turned > 0.0 && std::fabs(turned + turn) < M_PI - 0.05;
    if (merge && kind == Kind::BACKWARD)
      merge = std::hypot(b.x - run_start.x, b.y - run_start.y) <= options_.max_reverse - SAME;
    if (merge)
    {
      path.back() = b;
      turned += turn;
      continue;
    }
    run_start = path.back();
    path.push_back(b);
    last = kind;
    turned = turn;
  }
  path.front() = start;
  if (std::fabs(std::remainder(goal.yaw - path.back().yaw, 2.0 * M_PI)) > SAME ||
      !samePlace(goal, path.back()))
    path.push_back(goal);
  else
    path.back() = goal;
  return path;
}

bool DrivePlanner::nearObserved(const Pose2D& a, const Pose2D& b) const
{
  const double reach = world_.footprintRadius() + LATTICE_NEAR_OBSERVED;
  const PreparedMotion m = prepare(a, b);
  const int n = std::max(1, steps(m, NEAR_STEP));
  for (const WorldObject& o : world_.objects())
  {
    if (o.kind != WorldObjectKind::OBSERVED)
      continue;
    const double c = std::cos(o.box.yaw), s = std::sin(o.box.yaw);
    for (int i = 0; i <= n; ++i)
    {
      const Pose2D p = interpolate(m, static_cast<double>(i) / n);
      // The centre's distance from the box, in the box's frame.
      const double dx = p.x - o.box.x, dy = p.y - o.box.y;
      const double ex = std::max(0.0, std::fabs(c * dx + s * dy) - 0.5 * o.box.length);
      const double ey = std::max(0.0, std::fabs(-s * dx + c * dy) - 0.5 * o.box.width);
      if (std::hypot(ex, ey) <= reach)
        return true;
    }
  }
  return false;
}

std::vector<Pose2D> DrivePlanner::observedStretch(const std::vector<Pose2D>& lattice, uint32_t seed)
{
  // Segments k (lattice[k - 1] -> lattice[k]) that pass an observed obstacle: first .. last.
  std::size_t first = 0, last = 0;
  for (std::size_t k = 1; k < lattice.size(); ++k)
    if (nearObserved(lattice[k - 1], lattice[k]))
    {
      if (first == 0)
        first = k;
      last = k;
    }
  if (first == 0)
    return {};
  // A stretch away from the observed obstacles is driven as any drive is (no lattice).
  auto join = [&](const Pose2D& a, const Pose2D& b, uint32_t s)
  {
    const bool allowed = lattice_allowed_;
    lattice_allowed_ = false;
    std::string ignored;
    bool sampled = false;
    std::vector<Pose2D> w = firstPath(a, b, s, ignored, sampled);
    lattice_allowed_ = allowed;
    return w;
  };
  std::vector<Pose2D> path{lattice.front()};
  if (first > 1)
  {
    path = join(lattice.front(), lattice[first - 1], seed ^ 0x27d4eb2fu);
    if (path.empty())
      return {};
  }
  path.insert(path.end(), lattice.begin() + static_cast<std::ptrdiff_t>(first),
              lattice.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  if (last + 1 < lattice.size())
  {
    const std::vector<Pose2D> tail = join(lattice[last], lattice.back(), seed ^ 0x165667b1u);
    if (tail.empty())
      return {};
    path.insert(path.end(), tail.begin() + 1, tail.end());
  }
  return path;
}

}  // namespace asm_planner
