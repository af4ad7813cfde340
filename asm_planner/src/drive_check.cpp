// The drive planner's motion check: a motion's samples every DriveOptions::resolution of
// footprint travel, and the sweep check between them (DriveOptions::sweep_tolerance).
#include <algorithm>
#include <vector>

#include "asm_planner/drive_planner.h"

namespace asm_planner
{
namespace
{
/// Sets a world's inflation for a scope and back to zero after it.
class Inflated
{
 public:
  Inflated(MotionWorld& world, double inflation) : world_(world) { world_.setInflation(inflation); }
  ~Inflated() { world_.setInflation(0.0); }
  Inflated(const Inflated&) = delete;
  Inflated& operator=(const Inflated&) = delete;

 private:
  MotionWorld& world_;
};
}  // namespace

bool DrivePlanner::motionFree(const Pose2D& a, const Pose2D& b) const
{
  if (!poseFree(b))
    return false;
  const PreparedMotion m = prepare(a, b);
  if (options_.skid_steer)
  {
    // The poses where the turns meet the drive are the sweep's extremes: always checked.
    const SegmentMotion& s = m.motion;
    if (s.length > 0.0 && (!poseFree({a.x, a.y, s.heading}) || !poseFree({b.x, b.y, s.heading})))
      return false;
  }
  const int n = steps(m, options_.resolution);
  const double d = sweepStep(m, n);
  // Coarse to fine (odd multiples of each power of two): collisions show up early. With the
  // sweep check the samples are checked grown by d / 2 first (free so, they are free), and at
  // true size where that fails.
  int top = 1;
  while (2 * top < n)
    top *= 2;
  if (d > 0.0)
    near_.assign(n + 1, 0);
  {
    const Inflated grown(world_, 0.5 * d);
    for (int stride = top; stride >= 1; stride /= 2)
      for (int i = stride; i < n; i += 2 * stride)
      {
        const Pose2D p = interpolate(m, static_cast<double>(i) / n);
        if (poseFree(p))
          continue;
        if (!(d > 0.0))
          return false;
        world_.setInflation(0.0);
        const bool free = poseFree(p);
        world_.setInflation(0.5 * d);
        if (!free)
          return false;
        near_[i] = 1;
      }
  }
  if (!(d > 0.0))
    return true;
  return sweptIntervals(m, n, d, markEnds(m, n, d), nullptr);
}

double DrivePlanner::sweepStep(const PreparedMotion& m, int n) const
{
  const double tolerance = options_.sweep_tolerance;
  if (!(tolerance > 0.0))
    return 0.0;
  // Bounds every footprint point's travel per unit of t (with the interpolation's 1 mm floor
  // on the turning radius).
  const double d = std::max(displacement(m), options_.skid_steer ? m.total : 0.0) / n;
  return d > 2.0 * tolerance ? d : 0.0;
}

bool DrivePlanner::markEnds(const PreparedMotion& m, int n, double d) const
{
  const Inflated grown(world_, 0.5 * d);
  near_[n] = poseFree(m.b) ? 0 : 1;
  if (poseFree(m.a))
    return true;
  near_[0] = 1;
  world_.setInflation(0.0);
  return poseFree(m.a);
}

bool DrivePlanner::sweepFree(const PreparedMotion& m, int n, double* last_valid) const
{
  const double d = sweepStep(m, n);
  if (!(d > 0.0))
    return true;
  near_.assign(n + 1, 0);
  {
    const Inflated grown(world_, 0.5 * d);
    for (int i = 1; i < n; ++i)
      near_[i] = poseFree(interpolate(m, static_cast<double>(i) / n)) ? 0 : 1;
  }
  return sweptIntervals(m, n, d, markEnds(m, n, d), last_valid);
}

bool DrivePlanner::sweptIntervals(const PreparedMotion& m, int n, double d, bool start_free,
                                  double* last_valid) const
{
  // Grown by d / 2, the samples at both ends of an interval cover it; where one does not, the
  // interval is looked at more closely.
  for (int i = start_free ? 0 : 1; i < n; ++i)
  {
    if (!near_[i] && !near_[i + 1])
      continue;
    const double t0 = static_cast<double>(i) / n;
    if (splitFree(m, t0, static_cast<double>(i + 1) / n, d))
      continue;
    if (last_valid)
      *last_valid = t0;
    return false;
  }
  return true;
}

bool DrivePlanner::intervalFree(const PreparedMotion& m, double t0, double t1, double d) const
{
  if (d <= 2.0 * options_.sweep_tolerance)
    return true;
  {
    const Inflated grown(world_, 0.5 * d);
    if (poseFree(interpolate(m, t0)) && poseFree(interpolate(m, t1)))
      return true;
  }
  return splitFree(m, t0, t1, d);
}

bool DrivePlanner::splitFree(const PreparedMotion& m, double t0, double t1, double d) const
{
  const double mid = 0.5 * (t0 + t1);
  return poseFree(interpolate(m, mid)) && intervalFree(m, t0, mid, 0.5 * d) &&
         intervalFree(m, mid, t1, 0.5 * d);
}

}  // namespace asm_planner
