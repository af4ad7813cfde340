#include "asm_planner/drive_planner.h"

#include "drive_internal.h"
#include "reachability_internal.h"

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
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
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

Pose2D poseOf(const ob::State* s)
{
  const auto* se2 = s->as<SE2>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

/// A yaw in SO2StateSpace's bounds, [-pi, pi): std::remainder keeps pi itself (the yaw of a
/// lattice heading facing -x), which OMPL's SO(2) distance refuses.
double so2Yaw(double yaw)
{
  const double y = std::remainder(yaw, 2.0 * M_PI);
  return y >= M_PI ? -M_PI : y;
}

void setPose(ob::State* s, const Pose2D& p)
{
  auto* se2 = s->as<SE2>();
  se2->setXY(p.x, p.y);
  se2->setYaw(so2Yaw(p.yaw));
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
    s->as<SE2>()->setYaw(so2Yaw(yaw));
  }

  ob::RealVectorBounds bounds_;
};

/// SE(2) whose interpolation can follow the drive planner's motion model (for the skid-steer
/// base: turn, drive along the heading, turn), switched on for the second simplification of a
/// path whose first one failed its re-check: a shortcut then starts and ends at points that lie
/// on the motions the validator accepted. (With SE(2)'s straight interpolation they are off
/// them; an eighth of the four-square lattice's sampled drives came out of PathSimplifier
/// blocked, and the edge was impassable.) The first simplification and RRTConnect keep SE(2)'s
/// interpolation: it finds shorter paths, and RRTConnect's goal tree checks each extension
/// backwards, which a cut along the forward motion would not match.
class MotionStateSpace : public ob::SE2StateSpace
{
 public:
  explicit MotionStateSpace(const DrivePlanner* planner = nullptr) : planner_(planner) {}

  void setPlanner(const DrivePlanner* planner) { planner_ = planner; }

  void interpolate(const ob::State* from, const ob::State* to, double t,
                   ob::State* state) const override
  {
    if (!planner_)
      return ob::SE2StateSpace::interpolate(from, to, t, state);
    setPose(state, planner_->interpolate(poseOf(from), poseOf(to), t));
  }

 private:
  const DrivePlanner* planner_;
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

  /// While a path is simplified: accept a motion only when it is free in both directions.
  /// PathSimplifier::shortcutPath checks a shortcut from whichever of its two points it sampled
  /// first and then puts it into the path forwards, and a skid-steer motion turns at different
  /// places when driven backwards.
  void setBothDirections(bool both) { both_directions_ = both; }

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override
  {
    const bool ok = planner_.motionFree(poseOf(s1), poseOf(s2)) &&
                    (!both_directions_ || planner_.motionFree(poseOf(s2), poseOf(s1)));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override
  {
    if (both_directions_ && !planner_.motionFree(poseOf(s2), poseOf(s1)))
    {
      last_valid.second = 0.0;
      if (last_valid.first)
        setPose(last_valid.first, poseOf(s1));
      ++invalid_;
      return false;
    }
    const PreparedMotion m = planner_.prepare(poseOf(s1), poseOf(s2));
    const int n = planner_.steps(m, planner_.options().resolution);
    for (int i = 1; i <= n; ++i)
    {
      if (planner_.poseFree(planner_.interpolate(m, static_cast<double>(i) / n)))
        continue;
      last_valid.second = static_cast<double>(i - 1) / n;
      if (last_valid.first)
        setPose(last_valid.first, planner_.interpolate(m, last_valid.second));
      ++invalid_;
      return false;
    }
    double swept = 0.0;
    if (!planner_.sweepFree(m, n, &swept))
    {
      last_valid.second = swept;
      if (last_valid.first)
        setPose(last_valid.first, planner_.interpolate(m, swept));
      ++invalid_;
      return false;
    }
    ++valid_;
    return true;
  }

 private:
  const DrivePlanner& planner_;
  bool both_directions_ = false;
};

}  // namespace

using drive_detail::formatPose;

struct DrivePlanner::Impl
{
  std::shared_ptr<MotionStateSpace> space;
  std::shared_ptr<WorldMotionValidator> validator;
  ob::SpaceInformationPtr si;
  uint32_t sampler_seed = 0;
  uint32_t samplers = 0;  // samplers allocated in the current query
};

DrivePlanner::DrivePlanner(MotionWorld& world, const DriveOptions& options)
    : world_(world), options_(options), impl_(new Impl)
{
  world_.setFixedClearance(options_.drive_margin ? options_.fixed_clearance : 0.0);
  if (ompl::msg::getLogLevel() < ompl::msg::LOG_ERROR)
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // failures are reported in DriveResult
  const Rect& r = world.model().goal().environment.bounds;
  impl_->space = std::make_shared<MotionStateSpace>();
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
  impl_->validator = std::make_shared<WorldMotionValidator>(impl_->si.get(), *this);
  impl_->si->setMotionValidator(impl_->validator);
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
  const double r2 = options_.margin_exempt_radius * options_.margin_exempt_radius;
  for (const Pose2D& e : exempt_)
    if ((p.x - e.x) * (p.x - e.x) + (p.y - e.y) * (p.y - e.y) < r2)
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
    const PreparedMotion m = prepare(a, b);
    const int n = steps(m, options_.clearance_step);
    for (int i = 1; i <= n && best > 0.0; ++i)
      best = world_.clearance(interpolate(m, static_cast<double>(i) / n), best);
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
  // GNAT's pivots come from an unseeded generator, but its nearest() is exact: the pivots
  // change the search of the tree, not its answer (README: Determinism).
  planner->setNearestNeighbors<ompl::NearestNeighborsGNATNoThreadSafety>();
  ob::IterationTerminationCondition iterations(options_.max_iterations);
  const ob::PlannerTerminationCondition ptc = ob::plannerOrTerminationCondition(
      iterations, ob::timedPlannerTerminationCondition(options_.time_limit));
  const ob::PlannerStatus status = planner->solve(ptc);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<Pose2D> lattice;
  if (status != ob::PlannerStatus::EXACT_SOLUTION && lattice_allowed_)
    lattice = latticePath(start, goal);
  bool unobserved = false;  // lattice_observed_only dropped the lattice's path
  if (!lattice.empty() && options_.lattice_observed_only)
  {
    lattice = observedStretch(lattice, seed);
    unobserved = lattice.empty();
  }
  if (status != ob::PlannerStatus::EXACT_SOLUTION && lattice.empty())
  {
    // No measured time in the reason: it must be a deterministic function of the query.
    char buf[128];
    if (seconds >= options_.time_limit)
      std::snprintf(buf, sizeof buf, "RRTConnect: time limit %.2f s", options_.time_limit);
    else
      std::snprintf(buf, sizeof buf, "RRTConnect: none in %u iterations", options_.max_iterations);
    reason = buf;
    if (unobserved)
      reason +=
          "; skid-steer lattice: its path passes no observed obstacle, or the rest of it "
          "is no drive without the lattice";
    else if (lattice_allowed_)
      reason += "; skid-steer lattice: none within " + std::to_string(options_.lattice_states) +
                " states";
    return {};
  }
  og::PathGeometric lattice_solution(impl_->si);
  for (const Pose2D& p : lattice)
  {
    ob::ScopedState<ob::SE2StateSpace> st(impl_->space);
    setPose(st.get(), p);
    lattice_solution.append(st.get());
  }
  og::PathGeometric& solution =
      lattice.empty() ? *pdef->getSolutionPath()->as<og::PathGeometric>() : lattice_solution;
  auto waypoints = [&](const og::PathGeometric& p)
  {
    std::vector<Pose2D> w;
    for (std::size_t i = 0; i < p.getStateCount(); ++i)
      w.push_back(poseOf(p.getState(i)));
    if (w.size() < 2)
      w.resize(2);
    w.front() = start;
    w.back() = goal;
    return w;
  };
  auto blocked = [this](const std::vector<Pose2D>& w) -> std::size_t
  {
    // The first waypoint that cannot be reached from the one before, 0 when every one can.
    for (std::size_t i = 1; i < w.size(); ++i)
      if (!motionFree(w[i - 1], w[i]))
        return i;
    return 0;
  };
  SeededSimplifier simplifier(impl_->si, seed ^ 0xc2b2ae35u);
  simplifier.reduceVertices(solution);  // checks what it keeps, forwards: still free
  const og::PathGeometric reduced = solution;
  simplifier.shortcutPath(solution);
  std::vector<Pose2D> path = waypoints(solution);
  if (blocked(path) == 0)
    return path;
  // The shortcuts' ends were off the motions they cut, or a shortcut was checked backwards
  // (see MotionStateSpace): shortcut again with the motion model's interpolation and motions
  // checked both ways, whose every piece is free.
  solution = reduced;
  impl_->space->setPlanner(this);
  impl_->validator->setBothDirections(true);
  simplifier.shortcutPath(solution);
  impl_->space->setPlanner(nullptr);
  impl_->validator->setBothDirections(false);
  path = waypoints(solution);
  if (blocked(path) != 0)
    path = waypoints(reduced);
  // A guard for RRTConnect's paths (never seen to trigger); a lattice path can fail here where
  // its coarser checks passed a motion the planner's do not.
  if (const std::size_t i = blocked(path))
  {
    reason = std::string(lattice.empty() ? "RRTConnect" : "lattice") +
             " path failed its re-check at waypoint " + std::to_string(i);
    return {};
  }
  return path;
}

std::vector<Pose2D> DrivePlanner::firstPath(const Pose2D& start, const Pose2D& goal, uint32_t seed,
                                            std::string& reason, bool& sampled)
{
  sampled = false;
  std::vector<Pose2D> path = candidatePath(start, goal, false);
  if (!path.empty())
    return path;
  if (!connected(start, goal))
  {
    reason = "no free corridor for the robot's base connects them";
    return {};
  }
  path = candidatePath(start, goal, true);
  if (!path.empty())
    return path;
  sampled = true;
  std::string detail;
  path = sampledPath(start, goal, seed, detail);
  if (path.empty())
    reason = detail;
  return path;
}

DriveResult DrivePlanner::planFrom(const Pose2D& start, const Pose2D& goal, uint32_t seed)
{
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
  // ends of that stretch; a drive that cannot keep it is planned again keeping it from walls and
  // obstacles only (`fixed_only`).
  auto attempt = [&](bool framed, bool wide, bool fixed_only)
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
    world_.setWideFixedOnly(fixed_only);
    if (!poseFree(start))
      r.reason = why("start pose", start);
    else if (!poseFree(goal))
      r.reason = why("goal pose", goal);
    else
    {
      bool sampled = false;
      r.path = frame(firstPath(from, to, seed, r.reason, sampled));
      r.found = !r.path.empty();
      r.sampled = r.found && sampled;
      r.sampling_failed = !r.found && sampled;
    }
    world_.setWide(false);
    if (r.found && !canonicalYaws(r.path, r.reason, wide))
    {
      r.found = false;
      r.sampling_failed = r.sampled;
      r.path.clear();
    }
    world_.setWideFixedOnly(false);
    exempt_.clear();
  };
  // Both ends docked straight when both have room, else a plain drive. (Docking one end alone
  // makes drives longer than their lower bounds far more often: the four-square search then
  // expands ten times as many states.)
  const bool framed_both = back_out && run_in;
  // The lattice search keeps the margin from everything between the drive's ends: it is the
  // last resort of the first attempt (the second would repeat it).
  lattice_allowed_ = options_.lattice_states > 0;
  attempt(framed_both, options_.drive_margin, false);
  lattice_allowed_ = false;
  // Tight against the structure or the storage (the corridors between them, the last cell of
  // a row) is how drives dock; tight against a wall or an obstacle is where a drifting base
  // gets BLOCKED (the simulator stops 3 cm short), so the margin from those is never given up
  // (and with tight_against_structure false, from nothing).
  if (!r.found && options_.drive_margin && options_.tight_against_structure && poseFree(start) &&
      poseFree(goal))
    attempt(framed_both, true, true);
  if (r.found)
  {
    r.length = std::max(pathLength(r.path), distance(start, goal));
    r.clearance = pathClearance(r.path, options_.clearance_cap);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace asm_planner
