#include "asm_planner/drive_planner.h"

#include "drive_internal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

namespace asm_planner
{
namespace
{
namespace ob = ompl::base;
namespace og = ompl::geometric;
using SE2 = ob::SE2StateSpace::StateType;

constexpr double EPS = 1e-9;
constexpr double DETOUR_MARGIN = 0.2;  // detour corners: this far beyond the footprint radius

Pose2D poseOf(const ob::State* s)
{
  const auto* se2 = s->as<SE2>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

void setPose(ob::State* s, const Pose2D& p)
{
  auto* se2 = s->as<SE2>();
  se2->setXY(p.x, p.y);
  se2->setYaw(std::remainder(p.yaw, 2.0 * M_PI));
}

/// Uniform SE(2) sampler with its own seeded generator (OMPL's default samplers draw their seed
/// from the process-wide seed sequence, which would make results depend on query order).
class SeededSampler : public ob::StateSampler
{
 public:
  SeededSampler(const ob::StateSpace* space, uint32_t seed)
      : ob::StateSampler(space), bounds_(space->as<ob::SE2StateSpace>()->getBounds())
  {
    rng_.setLocalSeed(seed);
  }

  void sampleUniform(ob::State* s) override
  {
    s->as<SE2>()->setXY(rng_.uniformReal(bounds_.low[0], bounds_.high[0]),
                        rng_.uniformReal(bounds_.low[1], bounds_.high[1]));
    s->as<SE2>()->setYaw(rng_.uniformReal(-M_PI, M_PI));
  }

  void sampleUniformNear(ob::State* s, const ob::State* near, double distance) override
  {
    const Pose2D n = poseOf(near);
    set(s, n.x + rng_.uniformReal(-distance, distance), n.y + rng_.uniformReal(-distance, distance),
        n.yaw + rng_.uniformReal(-distance, distance));
  }

  void sampleGaussian(ob::State* s, const ob::State* mean, double std_dev) override
  {
    const Pose2D m = poseOf(mean);
    set(s, rng_.gaussian(m.x, std_dev), rng_.gaussian(m.y, std_dev), rng_.gaussian(m.yaw, std_dev));
  }

 private:
  void set(ob::State* s, double x, double y, double yaw) const
  {
    s->as<SE2>()->setXY(std::clamp(x, bounds_.low[0], bounds_.high[0]),
                        std::clamp(y, bounds_.low[1], bounds_.high[1]));
    s->as<SE2>()->setYaw(std::remainder(yaw, 2.0 * M_PI));
  }

  ob::RealVectorBounds bounds_;
};

/// RRTConnect and PathSimplifier with a per-query seed for their protected generators.
class SeededRRTConnect : public og::RRTConnect
{
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, uint32_t seed) : og::RRTConnect(si)
  {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier
{
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, uint32_t seed) : og::PathSimplifier(si)
  {
    rng_.setLocalSeed(seed);
  }
};

/// OMPL motion checks through DrivePlanner::motionFree, so that what the planner accepts is
/// exactly what the planner's output is checked with.
class WorldMotionValidator : public ob::MotionValidator
{
 public:
  WorldMotionValidator(ob::SpaceInformation* si, const DrivePlanner& planner)
      : ob::MotionValidator(si), planner_(planner)
  {
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override
  {
    const bool ok = planner_.motionFree(poseOf(s1), poseOf(s2));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override
  {
    const Pose2D a = poseOf(s1);
    const Pose2D b = poseOf(s2);
    const int n = planner_.steps(a, b, planner_.options().resolution);
    for (int i = 1; i <= n; ++i)
    {
      if (planner_.poseFree(planner_.interpolate(a, b, static_cast<double>(i) / n)))
        continue;
      last_valid.second = static_cast<double>(i - 1) / n;
      if (last_valid.first)
        setPose(last_valid.first, planner_.interpolate(a, b, last_valid.second));
      ++invalid_;
      return false;
    }
    ++valid_;
    return true;
  }

 private:
  const DrivePlanner& planner_;
};

}  // namespace

using drive_detail::formatPose;

struct DrivePlanner::Impl
{
  std::shared_ptr<ob::SE2StateSpace> space;
  ob::SpaceInformationPtr si;
  uint32_t sampler_seed = 0;
  uint32_t samplers = 0;  // samplers allocated in the current query
};

DrivePlanner::DrivePlanner(MotionWorld& world, const DriveOptions& options)
    : world_(world), options_(options), impl_(new Impl)
{
  if (ompl::msg::getLogLevel() < ompl::msg::LOG_ERROR)
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // failures are reported in DriveResult
  const Rect& r = world.model().goal().environment.bounds;
  impl_->space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, r.min[0]);
  bounds.setLow(1, r.min[1]);
  bounds.setHigh(0, std::max(r.max[0], r.min[0] + EPS));
  bounds.setHigh(1, std::max(r.max[1], r.min[1] + EPS));
  impl_->space->setBounds(bounds);
  Impl* impl = impl_.get();
  impl_->space->setStateSamplerAllocator(
      [impl](const ob::StateSpace* space)
      {
        return std::make_shared<SeededSampler>(space,
                                               impl->sampler_seed + 0x9e3779b9u * impl->samplers++);
      });
  impl_->si = std::make_shared<ob::SpaceInformation>(impl_->space);
  impl_->si->setStateValidityChecker([this](const ob::State* s) { return poseFree(poseOf(s)); });
  impl_->si->setMotionValidator(std::make_shared<WorldMotionValidator>(impl_->si.get(), *this));
  impl_->si->setup();
}

DrivePlanner::~DrivePlanner() = default;

double DrivePlanner::pathLength(const std::vector<Pose2D>& path)
{
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    length += distance(path[i - 1], path[i]);
  return length;
}

bool DrivePlanner::marginExempt(const Pose2D& p) const
{
  for (const Pose2D& e : exempt_)
    if (std::hypot(p.x - e.x, p.y - e.y) < options_.margin_exempt_radius)
      return true;
  return false;
}

bool DrivePlanner::poseFree(const Pose2D& p) const
{
  const Rect& r = world_.model().goal().environment.bounds;
  if (p.x < r.min[0] - EPS || p.x > r.max[0] + EPS || p.y < r.min[1] - EPS || p.y > r.max[1] + EPS)
    return false;
  if (world_.wide() && marginExempt(p))
  {
    world_.setWide(false);
    const bool free = world_.robotFree(p);
    world_.setWide(true);
    return free;
  }
  return world_.robotFree(p);
}

bool DrivePlanner::motionFree(const Pose2D& a, const Pose2D& b) const
{
  if (!poseFree(b))
    return false;
  if (options_.skid_steer)
  {
    // The poses where the turns meet the drive are the sweep's extremes: always checked.
    const SegmentMotion m = segmentMotion(a, b, options_.max_reverse);
    if (m.length > 0.0 && (!poseFree({a.x, a.y, m.heading}) || !poseFree({b.x, b.y, m.heading})))
      return false;
  }
  const int n = steps(a, b, options_.resolution);
  // Coarse to fine (odd multiples of each power of two): collisions show up early.
  int top = 1;
  while (2 * top < n)
    top *= 2;
  for (int stride = top; stride >= 1; stride /= 2)
    for (int i = stride; i < n; i += 2 * stride)
      if (!poseFree(interpolate(a, b, static_cast<double>(i) / n)))
        return false;
  return true;
}

double DrivePlanner::pathClearance(const std::vector<Pose2D>& path, double cap) const
{
  double best = cap;
  if (path.empty())
    return best;
  best = world_.clearance(path.front(), best);
  for (std::size_t k = 1; k < path.size() && best > 0.0; ++k)
  {
    const Pose2D& a = path[k - 1];
    const Pose2D& b = path[k];
    const int n = steps(a, b, options_.clearance_step);
    for (int i = 1; i <= n && best > 0.0; ++i)
      best = world_.clearance(interpolate(a, b, static_cast<double>(i) / n), best);
  }
  return best;
}

std::vector<Pose2D> DrivePlanner::sampledPath(const Pose2D& start, const Pose2D& goal,
                                              uint32_t seed, std::string& reason)
{
  const auto t0 = std::chrono::steady_clock::now();
  impl_->sampler_seed = seed;
  impl_->samplers = 0;
  auto pdef = std::make_shared<ob::ProblemDefinition>(impl_->si);
  ob::ScopedState<ob::SE2StateSpace> s(impl_->space);
  ob::ScopedState<ob::SE2StateSpace> g(impl_->space);
  setPose(s.get(), start);
  setPose(g.get(), goal);
  pdef->setStartAndGoalStates(s, g);
  auto planner = std::make_shared<SeededRRTConnect>(impl_->si, seed ^ 0x85ebca6bu);
  planner->setProblemDefinition(pdef);
  // Exact linear nearest neighbours: GNAT's pivot choice draws from an unseeded generator.
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  ob::IterationTerminationCondition iterations(options_.max_iterations);
  const ob::PlannerTerminationCondition ptc = ob::plannerOrTerminationCondition(
      iterations, ob::timedPlannerTerminationCondition(options_.time_limit));
  const ob::PlannerStatus status = planner->solve(ptc);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (status != ob::PlannerStatus::EXACT_SOLUTION)
  {
    // No measured time in the reason: it must be a deterministic function of the query.
    char buf[128];
    if (seconds >= options_.time_limit)
      std::snprintf(buf, sizeof buf, "RRTConnect: time limit %.2f s", options_.time_limit);
    else
      std::snprintf(buf, sizeof buf, "RRTConnect: none in %u iterations", options_.max_iterations);
    reason = buf;
    return {};
  }
  og::PathGeometric& solution = *pdef->getSolutionPath()->as<og::PathGeometric>();
  SeededSimplifier simplifier(impl_->si, seed ^ 0xc2b2ae35u);
  simplifier.reduceVertices(solution);
  simplifier.shortcutPath(solution);
  std::vector<Pose2D> path;
  for (std::size_t i = 0; i < solution.getStateCount(); ++i)
    path.push_back(poseOf(solution.getState(i)));
  if (path.size() < 2)
    path.resize(2);
  path.front() = start;
  path.back() = goal;
  for (std::size_t i = 1; i < path.size(); ++i)
  {
    if (!motionFree(path[i - 1], path[i]))  // guard: should never trigger
    {
      reason = "RRTConnect path failed its re-check at waypoint " + std::to_string(i);
      return {};
    }
  }
  return path;
}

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

DriveResult DrivePlanner::plan(const Pose2D& start, const Pose2D& goal, uint32_t seed)
{
  if (options_.escape_distance > 0.0 && !poseFree(start) && poseFree(goal))
  {
    // Backwards first: what stopped the robot is usually ahead of it.
    for (int k = 1; 0.05 * k <= options_.escape_distance + 1e-9; ++k)
    {
      for (double dir : {-1.0, 1.0})
      {
        const double d = 0.05 * k * dir;
        const Pose2D p{start.x + d * std::cos(start.yaw), start.y + d * std::sin(start.yaw),
                       start.yaw};
        if (!poseFree(p))
          continue;
        DriveOptions no_escape = options_;
        no_escape.escape_distance = 0.0;
        std::swap(options_, no_escape);
        DriveResult r = plan(p, goal, seed);
        std::swap(options_, no_escape);
        if (r.found)
        {
          r.path.insert(r.path.begin(), start);
          r.length += std::fabs(d);
          r.escaped = std::fabs(d);
        }
        else
        {
          r.reason = "after escaping the start " + formatPose(start) + " to " + formatPose(p) +
                     ": " + r.reason;
        }
        return r;
      }
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  DriveResult r;
  auto why = [this](const char* what, const Pose2D& p)
  {
    const Rect& b = world_.model().goal().environment.bounds;
    if (p.x < b.min[0] - EPS || p.x > b.max[0] + EPS || p.y < b.min[1] - EPS ||
        p.y > b.max[1] + EPS)
      return std::string(what) + " " + formatPose(p) + " is outside the room";
    bool by_carried = false;
    const int hit = world_.robotCollision(p, &by_carried);
    return std::string(what) + " " + formatPose(p) + (by_carried ? ": the carried component" : "") +
           " collides with " + (hit >= 0 ? world_.objects()[hit].name : std::string("?"));
  };
  // Skid-steer: leave the start by backing out straight and reach the goal by driving in
  // straight, so that the turns happen away from what the robot docks at (and odometry drift
  // along the way does not swing the carried component into it); plain drives when there is no
  // room for that.
  const double out = options_.skid_steer ? options_.dock_distance : 0.0;
  const Pose2D backed{start.x - out * std::cos(start.yaw), start.y - out * std::sin(start.yaw),
                      start.yaw};
  const Pose2D before{goal.x - out * std::cos(goal.yaw), goal.y - out * std::sin(goal.yaw),
                      goal.yaw};
  const bool room = out > 0.0 && distance(start, goal) > 2.0 * out;
  const bool back_out = room && poseFree(start) && poseFree(backed) && motionFree(start, backed);
  const bool run_in = room && poseFree(goal) && poseFree(before) && motionFree(before, goal);
  // Between the docking segments the robot keeps DRIVE_MARGIN of clearance, except near the
  // ends of that stretch; a drive that cannot keep it is planned again at true size.
  auto attempt = [&](bool framed, bool wide)
  {
    const Pose2D& from = framed ? backed : start;
    const Pose2D& to = framed ? before : goal;
    auto frame = [&](std::vector<Pose2D> core)
    {
      if (core.empty())
        return core;
      if (framed)
      {
        core.insert(core.begin(), start);
        core.push_back(goal);
      }
      return core;
    };
    exempt_ = {start, goal, from, to};
    r = DriveResult();
    world_.setWide(wide);
    if (!poseFree(start))
      r.reason = why("start pose", start);
    else if (!poseFree(goal))
      r.reason = why("goal pose", goal);
    else if (!(r.path = frame(candidatePath(from, to, false))).empty())
      r.found = true;
    else if (!connected(from, to))
      r.reason = "no free corridor for the robot's base connects them";
    else if (!(r.path = frame(candidatePath(from, to, true))).empty())
      r.found = true;
    else
    {
      std::string detail;
      r.path = frame(sampledPath(from, to, seed, detail));
      r.found = r.sampled = !r.path.empty();
      if (!r.found)
        r.reason = detail;
    }
    world_.setWide(false);
    if (r.found && !canonicalYaws(r.path, r.reason, wide))
    {
      r.found = false;
      r.path.clear();
    }
    r.margin = r.found && wide;
    exempt_.clear();
  };
  // Both ends docked straight when both have room, else a plain drive. (Docking one end alone
  // makes drives longer than their lower bounds far more often: the four-square search then
  // expands ten times as many states.)
  const bool framed_both = back_out && run_in;
  attempt(framed_both, options_.drive_margin);
  if (!r.found && options_.drive_margin && poseFree(start) && poseFree(goal))
    attempt(framed_both, false);
  if (r.found)
  {
    r.length = std::max(pathLength(r.path), distance(start, goal));
    r.clearance = pathClearance(r.path, options_.clearance_cap);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace asm_planner
