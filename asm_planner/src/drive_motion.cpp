// The skid-steer motion model of the drive planner: SegmentMotion, the interpolation and
// sampling of a motion, and the canonical waypoint yaws (see drive_planner.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "asm_planner/drive_planner.h"
#include "drive_internal.h"

namespace asm_planner
{
namespace
{
constexpr double EPS = 1e-9;
}  // namespace

using drive_detail::formatPose;

SegmentMotion segmentMotion(const Pose2D& a, const Pose2D& b, double max_reverse)
{
  SegmentMotion m;
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  m.length = std::hypot(dx, dy);
  if (m.length < 1e-9)
  {
    m.length = 0.0;
    m.heading = a.yaw;
    m.turn_end = std::remainder(b.yaw - a.yaw, 2.0 * M_PI);
    return m;
  }
  const double direction = std::atan2(dy, dx);
  m.reverse = std::cos(a.yaw - direction) < 0.0 && std::cos(b.yaw - direction) < 0.0 &&
              m.length <= max_reverse + 1e-9;
  m.heading = m.reverse ? std::remainder(direction + M_PI, 2.0 * M_PI) : direction;
  m.turn_start = std::remainder(m.heading - a.yaw, 2.0 * M_PI);
  m.turn_end = std::remainder(b.yaw - m.heading, 2.0 * M_PI);
  return m;
}

std::vector<Pose2D> retracePath(const Pose2D& from, const std::vector<Pose2D>& drive,
                                double max_reverse, double piece)
{
  if (drive.size() < 2)
    return {};
  piece = std::max(1e-2, std::min(piece, max_reverse));
  // The segment `from` is on (the nearest), and where on it.
  std::size_t seg = 0;
  double best = std::numeric_limits<double>::infinity();
  double at = 0.0;
  for (std::size_t i = 0; i + 1 < drive.size(); ++i)
  {
    const Pose2D& a = drive[i];
    const Pose2D& b = drive[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    const double t = len2 > 1e-12
                         ? std::clamp(((from.x - a.x) * dx + (from.y - a.y) * dy) / len2, 0.0, 1.0)
                         : 0.0;
    const double d = std::hypot(a.x + t * dx - from.x, a.y + t * dy - from.y);
    if (d < best - 1e-9)
    {
      best = d;
      seg = i;
      at = t;
    }
  }
  std::vector<Pose2D> out{from};
  for (std::size_t i = seg + 1; i-- > 0;)
  {
    const Pose2D& a = drive[i];
    const Pose2D& b = drive[i + 1];
    const double heading = segmentMotion(a, b, max_reverse).heading;
    const double t0 = i == seg ? at : 1.0;
    Pose2D q{a.x + t0 * (b.x - a.x), a.y + t0 * (b.y - a.y), heading};
    if (i != seg)
      out.push_back(q);  // at b: turn back onto this segment's heading
    const double len = std::hypot(q.x - a.x, q.y - a.y);
    const int n = static_cast<int>(std::ceil(len / piece - 1e-9));
    for (int k = 1; k <= n; ++k)
    {
      const double f = static_cast<double>(k) / n;
      out.push_back({q.x + f * (a.x - q.x), q.y + f * (a.y - q.y), heading});
    }
    if (n == 0 && i == seg)
      out.push_back({a.x, a.y, heading});
  }
  if (std::fabs(std::remainder(out.back().yaw - drive.front().yaw, 2.0 * M_PI)) > 1e-9)
    out.push_back(drive.front());  // the turn the drive began with, undone
  return out;
}

PreparedMotion DrivePlanner::prepare(const Pose2D& a, const Pose2D& b) const
{
  PreparedMotion p;
  p.a = a;
  p.b = b;
  p.radius = world_.footprintRadius();
  if (!options_.skid_steer)
  {
    p.yaw_change = std::remainder(b.yaw - a.yaw, 2.0 * M_PI);
    return p;
  }
  p.motion = segmentMotion(a, b, options_.max_reverse);
  const double r = std::max(p.radius, 1e-3);
  p.turn_start_length = std::fabs(p.motion.turn_start) * r;
  p.turn_end_length = std::fabs(p.motion.turn_end) * r;
  p.total = p.turn_start_length + p.motion.length + p.turn_end_length;
  return p;
}

Pose2D DrivePlanner::interpolate(const Pose2D& a, const Pose2D& b, double t) const
{
  if (t >= 1.0)
    return b;
  return interpolate(prepare(a, b), t);
}

Pose2D DrivePlanner::interpolate(const PreparedMotion& p, double t) const
{
  const Pose2D& a = p.a;
  const Pose2D& b = p.b;
  if (t >= 1.0)
    return b;
  if (!options_.skid_steer)
    return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
            std::remainder(a.yaw + t * p.yaw_change, 2.0 * M_PI)};
  const SegmentMotion& m = p.motion;
  const double t1 = p.turn_start_length;
  const double t2 = m.length;
  const double t3 = p.turn_end_length;
  if (p.total <= 0.0)
    return b;
  double s = t * p.total;
  if (s <= t1)
    return {a.x, a.y, std::remainder(a.yaw + m.turn_start * (s / t1), 2.0 * M_PI)};
  s -= t1;
  if (s <= t2)
  {
    const double f = t2 > 0.0 ? s / t2 : 1.0;
    return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), m.heading};
  }
  s -= t2;
  return {b.x, b.y, std::remainder(m.heading + m.turn_end * (s / t3), 2.0 * M_PI)};
}

int DrivePlanner::steps(const Pose2D& a, const Pose2D& b, double step) const
{
  return steps(prepare(a, b), step);
}

double DrivePlanner::displacement(const PreparedMotion& p) const
{
  // Translation plus radius times rotation bounds every footprint point's displacement.
  const double radius = p.radius;
  if (options_.skid_steer)
    return p.motion.length +
           radius * (std::fabs(p.motion.turn_start) + std::fabs(p.motion.turn_end));
  return std::hypot(p.b.x - p.a.x, p.b.y - p.a.y) + radius * std::fabs(p.yaw_change);
}

int DrivePlanner::steps(const PreparedMotion& p, double step) const
{
  return std::max(1, static_cast<int>(std::ceil(displacement(p) / step - EPS)));
}

bool DrivePlanner::canonicalYaws(std::vector<Pose2D>& path, std::string& why, bool wide_core) const
{
  if (!options_.skid_steer)
  {
    // Holonomic: face along the next segment where that stays free (the paper's drives).
    for (std::size_t i = 1; i + 1 < path.size(); ++i)
    {
      const double dx = path[i + 1].x - path[i].x;
      const double dy = path[i + 1].y - path[i].y;
      if (std::hypot(dx, dy) < 1e-6)
        continue;
      Pose2D p = path[i];
      p.yaw = std::atan2(dy, dx);
      if (poseFree(p) && motionFree(path[i - 1], p) && motionFree(p, path[i + 1]))
        path[i] = p;
    }
    return true;
  }
  // Each interior waypoint takes the driving heading of the segment before or after it, so
  // that the base turns there exactly as a Goto controller turns between two segments (the
  // shorter way from one heading to the other), and every segment keeps its direction
  // (forward / backwards: the rule depends on both waypoint yaws).
  const std::size_t n = path.size();
  std::vector<SegmentMotion> want(n);
  for (std::size_t i = 1; i < n; ++i)
    want[i] = segmentMotion(path[i - 1], path[i], options_.max_reverse);
  auto keeps = [&](std::size_t k)
  {
    if (k < 1 || k >= n || want[k].length == 0.0)
      return true;
    return segmentMotion(path[k - 1], path[k], options_.max_reverse).reverse == want[k].reverse;
  };
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    if (want[i].length == 0.0 || want[i + 1].length == 0.0)
      continue;
    const double original = path[i].yaw;
    bool done = false;
    for (double yaw : {want[i + 1].heading, want[i].heading})
    {
      path[i].yaw = yaw;
      if ((done = keeps(i) && keeps(i + 1)))
        break;
    }
    if (!done)
    {
      path[i].yaw = original;
      why = "the skid-steer base cannot keep the driving directions at waypoint " +
            std::to_string(i) + " " + formatPose(path[i]);
      return false;
    }
  }
  for (std::size_t i = 1; i < path.size(); ++i)
  {
    // The docking segments (first and last) at true size, the rest with the drive margin.
    world_.setWide(wide_core && i > 1 && i + 1 < path.size());
    const bool free = motionFree(path[i - 1], path[i]);
    world_.setWide(false);
    if (!free)
    {
      why = "the skid-steer base cannot drive waypoint " + std::to_string(i - 1) + " " +
            formatPose(path[i - 1]) + " -> " + formatPose(path[i]) + " (turning in place collides)";
      return false;
    }
  }
  return true;
}

}  // namespace asm_planner
