// DrivePlanner::plan(): the way out of a start pose in collision, then planFrom().
#include <algorithm>
#include <cmath>

#include "asm_planner/drive_planner.h"
#include "drive_internal.h"
#include "geometry2d.h"

namespace asm_planner
{
namespace
{
constexpr double ESCAPE_STEP = 0.05;         // m
constexpr double ESCAPE_TURN = M_PI / 12.0;  // rad
constexpr int ESCAPE_TURNS = 6;              // up to 90 degrees either way
constexpr std::size_t ESCAPE_TRIES = 3;      // escapes a drive is planned from
constexpr double ESCAPE_SHRINK = 0.01;       // m, the steps of the start's overlap

/// A world box as a planar box, shrunk by `shrink` on every side.
geometry::OrientedBox planar(const WorldBox& b, double shrink)
{
  return {{b.x, b.y},
          {std::max(0.0, 0.5 * b.length - shrink), std::max(0.0, 0.5 * b.width - shrink)},
          b.yaw};
}
}  // namespace

/// How deep a start pose in collision overlaps what it touches, and whether a pose goes no
/// deeper. The check is planar and per object: what the start overlaps may be overlapped no
/// deeper than at the start (the robot shrunk by that overlap stays clear of it), anything else
/// not at all. (Shrinking against everything would let a turn swing a corner into a wall that a
/// robot standing in truth a few centimetres off would hit.)
class DrivePlanner::StartOverlap
{
 public:
  StartOverlap(const MotionWorld& w, const Pose2D& start, double most)
      : w_(w), held_(w.scene().carried)
  {
    for (std::size_t i = 0; i < w.objects().size(); ++i)
    {
      if (!w.counts(static_cast<int>(i)))
        continue;
      const WorldObject& o = w.objects()[i];
      boxes_.push_back(planar(o.box, 0.0));
      carried_counts_.push_back(w.countsForCarried(static_cast<int>(i)));
      grow_.push_back(w.isFixed(static_cast<int>(i)) ? w.fixedClearance() : 0.0);
    }
    stuck_.assign(boxes_.size(), 0);
    for (std::size_t i = 0; i < boxes_.size(); ++i)
      stuck_[i] = hits(start, i, 0.0);
    while (overlap_ <= most + 1e-9 && !clearOfStuck(start, overlap_))
      overlap_ += ESCAPE_SHRINK;
    within_ = overlap_ <= most + 1e-9;
  }

  /// True when the start overlaps what it touches by at most the `most` it was built with.
  bool within() const { return within_; }
  /// True when `p` is in the room, overlaps what the start overlaps no deeper, and touches
  /// nothing else.
  bool clear(const Pose2D& p) const
  {
    const Rect& room = w_.model().goal().environment.bounds;
    if (p.x < room.min[0] || p.x > room.max[0] || p.y < room.min[1] || p.y > room.max[1])
      return false;
    for (std::size_t i = 0; i < boxes_.size(); ++i)
      if (hits(p, i, stuck_[i] ? overlap_ : 0.0))
        return false;
    return true;
  }

 private:
  bool hits(const Pose2D& p, std::size_t i, double shrink) const
  {
    if (geometry::overlap(planar(w_.robotBox(p), shrink - grow_[i]), boxes_[i]))
      return true;
    // The world grows the carried component's true size by the clearance (not its shrunk one).
    const double carried_shrink = grow_[i] > 0.0 ? shrink - grow_[i] : shrink + CARRY_MARGIN;
    return held_.component >= 0 && carried_counts_[i] &&
           geometry::overlap(planar(w_.carriedBox(p, held_), carried_shrink), boxes_[i]);
  }
  bool clearOfStuck(const Pose2D& p, double shrink) const
  {
    for (std::size_t i = 0; i < boxes_.size(); ++i)
      if (stuck_[i] && hits(p, i, shrink))
        return false;
    return true;
  }

  const MotionWorld& w_;
  CarriedComponent held_;
  std::vector<geometry::OrientedBox> boxes_;
  std::vector<char> carried_counts_;
  std::vector<double> grow_;  // the world's fixed clearance round walls and obstacles
  std::vector<char> stuck_;
  double overlap_ = 0.0;
  bool within_ = false;
};

std::size_t DrivePlanner::firstCollision(const std::vector<Pose2D>& path) const
{
  std::size_t i = 1;
  if (!path.empty() && !poseFree(path.front()) && options_.escape_distance > 0.0)
  {
    // Left as an escape is: no deeper into what the start overlaps, until a pose is free.
    const StartOverlap overlap(world_, path.front(), options_.escape_overlap);
    if (!overlap.within())
      return 1;
    for (; i < path.size() && !poseFree(path[i - 1]); ++i)
    {
      const int n = std::max(1, steps(path[i - 1], path[i], options_.resolution));
      for (int k = 1; k <= n; ++k)
        if (!overlap.clear(interpolate(path[i - 1], path[i], static_cast<double>(k) / n)))
          return i;
    }
  }
  for (; i < path.size(); ++i)
    if (!motionFree(path[i - 1], path[i]))
      return i;
  return 0;
}

std::vector<std::vector<Pose2D>> DrivePlanner::escapes(const Pose2D& start, std::size_t most) const
{
  struct Move
  {
    double effort;
    double turn;
    double drive;
  };
  std::vector<Move> moves;
  const double radius = world_.footprintRadius();
  const int drives = static_cast<int>(std::floor(options_.escape_distance / ESCAPE_STEP + 1e-9));
  // Generated turn-free and backwards first: what stopped the robot is usually ahead of it.
  for (int t = 0; t <= ESCAPE_TURNS; ++t)
    for (int ts : {1, -1})
    {
      if (t == 0 && ts < 0)
        continue;
      for (int d = 0; d <= drives; ++d)
        for (int ds : {-1, 1})
        {
          if ((d == 0 && ds > 0) || (t == 0 && d == 0))
            continue;
          const double turn = ts * t * ESCAPE_TURN, drive = ds * d * ESCAPE_STEP;
          moves.push_back({std::fabs(drive) + radius * std::fabs(turn), turn, drive});
        }
    }
  std::stable_sort(moves.begin(), moves.end(),
                   [](const Move& a, const Move& b) { return a.effort < b.effort - 1e-9; });
  const StartOverlap overlap(world_, start, options_.escape_overlap);
  std::vector<std::vector<Pose2D>> found;
  if (!overlap.within())
    return found;
  auto goes_no_deeper = [&](const Pose2D& a, const Pose2D& b)
  {
    const double turn = std::remainder(b.yaw - a.yaw, 2.0 * M_PI);
    const double len = std::hypot(b.x - a.x, b.y - a.y) + std::fabs(turn) * radius;
    const int n = std::max(1, static_cast<int>(std::ceil(len / options_.resolution)));
    for (int i = 1; i <= n; ++i)
    {
      const double t = static_cast<double>(i) / n;
      if (!overlap.clear({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.yaw + t * turn}))
        return false;
    }
    return true;
  };
  for (const Move& m : moves)
  {
    if (found.size() >= most)
      break;
    const double yaw = std::remainder(start.yaw + m.turn, 2.0 * M_PI);
    std::vector<Pose2D> path{start};
    if (m.turn != 0.0)
      path.push_back({start.x, start.y, yaw});
    if (m.drive != 0.0)
      path.push_back({start.x + m.drive * std::cos(yaw), start.y + m.drive * std::sin(yaw), yaw});
    if (!poseFree(path.back()))
      continue;
    bool ok = true;
    for (std::size_t k = 0; ok && k + 1 < path.size(); ++k)
      ok = goes_no_deeper(path[k], path[k + 1]);
    if (ok)
      found.push_back(std::move(path));
  }
  return found;
}

DriveResult DrivePlanner::plan(const Pose2D& start, const Pose2D& goal, uint32_t seed)
{
  return planEscaping(start, goal, seed, 0, ESCAPE_TRIES);
}

DriveResult DrivePlanner::planOneOff(const Pose2D& start, const Pose2D& goal, uint32_t seed,
                                     int attempts)
{
  // Every attempt plans once: from the start, or from another escape when the start is in
  // collision (each try costs up to RRTConnect's budget; a re-plan from a blocked robot would
  // pay it `attempts` times per escape otherwise).
  DriveResult r = planEscaping(start, goal, seed, 0, 1);
  for (int k = 1; k < attempts && !r.found && r.sampling_failed; ++k)
  {
    const double seconds = r.seconds;
    r = planEscaping(start, goal, seed + 0x9e3779b9u * static_cast<uint32_t>(k),
                     static_cast<std::size_t>(k), 1);
    r.seconds += seconds;
    if (!r.found && (k + 1 == attempts || !r.sampling_failed))
      r.reason += " (" + std::to_string(k + 1) + " seeds tried)";
  }
  return r;
}

DriveResult DrivePlanner::planReturn(const Pose2D& start, const Pose2D& goal, uint32_t seed)
{
  DriveResult r = planOneOff(start, goal, seed);
  const uint64_t states = options_.return_lattice_states;
  if (r.found || !r.sampling_failed || !options_.skid_steer || states == 0 ||
      options_.lattice_states > 0)
    return r;
  // A return is planned once: its tight drive is worth trying anywhere.
  const bool observed_only = options_.lattice_observed_only;
  options_.lattice_states = states;
  options_.lattice_observed_only = false;
  DriveResult l = planEscaping(start, goal, seed, 0, 1);
  options_.lattice_states = 0;
  options_.lattice_observed_only = observed_only;
  l.seconds += r.seconds;
  if (l.found)
    return l;
  r.reason += "; skid-steer lattice: none within " + std::to_string(states) + " states";
  r.seconds = l.seconds;
  return r;
}

DriveResult DrivePlanner::planEscaping(const Pose2D& start, const Pose2D& goal, uint32_t seed,
                                       std::size_t first, std::size_t tries)
{
  if (options_.escape_distance <= 0.0 || poseFree(start) || !poseFree(goal))
    return planFrom(start, goal, seed);
  const std::vector<std::vector<Pose2D>> ways = escapes(start, ESCAPE_TRIES);
  if (ways.empty())
    return planFrom(start, goal, seed);  // no way out within reach: refused with the reason
  DriveResult first_failure;
  double seconds = 0.0;
  for (std::size_t t = 0; t < std::min(tries, ways.size()); ++t)
  {
    const std::vector<Pose2D>& way = ways[(first + t) % ways.size()];
    DriveResult r = planFrom(way.back(), goal, seed);
    seconds += r.seconds;
    if (r.found)
    {
      r.path.insert(r.path.begin(), way.begin(), way.end() - 1);
      r.length += pathLength(way);
      r.seconds = seconds;
      return r;
    }
    if (t == 0)
    {
      first_failure = r;
      first_failure.reason = "after escaping the start " + drive_detail::formatPose(start) +
                             " to " + drive_detail::formatPose(way.back()) + ": " + r.reason;
    }
  }
  if (std::min(tries, ways.size()) > 1)
    first_failure.reason +=
        " (and from " + std::to_string(std::min(tries, ways.size()) - 1) + " other escapes)";
  first_failure.seconds = seconds;
  return first_failure;
}

}  // namespace asm_planner
