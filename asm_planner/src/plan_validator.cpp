#include "asm_planner/plan_validator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>

#include "geometry2d.h"

namespace asm_planner
{
namespace
{
/// validatePlanPaths(): between its samples, every pose is checked to within this (m).
constexpr double PATH_FLOOR = 0.0005;

Outcome bad(std::size_t step, const std::string& what)
{
  return Outcome::failure(StatusCode::INVALID_REQUEST,
                          "step " + std::to_string(step + 1) + ": " + what);
}
}  // namespace

Outcome validatePlan(const AssemblyGraph& graph, const Plan& plan)
{
  const AssemblyModel& model = graph.model();
  const int n = graph.components();
  std::set<int> current;
  for (int c : plan.initial)
  {
    if (c < 0 || c >= n || !current.insert(c).second)
      return Outcome::failure(StatusCode::INVALID_REQUEST,
                              "initial state names a bad or repeated component");
  }
  std::vector<Word> s(graph.words(), 0);
  for (int c : current)
    setBit(s.data(), c);
  if (!graph.isValid(s.data()))
    return Outcome::failure(StatusCode::INVALID_REQUEST,
                            "initial state is not a valid partial structure");

  for (std::size_t i = 0; i < plan.steps.size(); ++i)
  {
    const PlanStep& st = plan.steps[i];
    if (st.component < 0 || st.component >= n)
      return bad(i, "component index out of range");
    if (model.component(st.component).id != st.component_id)
      return bad(i, "component id '" + st.component_id + "' does not match index");
    if (std::set<int>(st.source.begin(), st.source.end()) != current ||
        st.source.size() != current.size())
      return bad(i, "source state is not the state the previous step left");
    if (current.count(st.component))
      return bad(i, "component " + st.component_id + " is already installed");
    std::set<int> next = current;
    next.insert(st.component);
    if (std::set<int>(st.target.begin(), st.target.end()) != next ||
        st.target.size() != next.size())
      return bad(i, "target state is not the source plus " + st.component_id);
    if (!graph.canAdd(s.data(), st.component))
    {
      std::vector<Word> t = s;
      setBit(t.data(), st.component);
      const int stuck = graph.stranded(t.data());
      if (stuck >= 0 && graph.isValid(t.data()) && !graph.isInternal(t.data(), st.component))
        return bad(i, "installing " + st.component_id + " leaves " + model.component(stuck).id +
                          " enclosed: it could never be installed");
      return bad(i, "installing " + st.component_id +
                        " is not an allowed step (disconnected, or enclosed by a closed cell)");
    }
    setBit(s.data(), st.component);
    if (!graph.isValid(s.data()))
      return bad(i,
                 "state after installing " + st.component_id + " is not a valid partial structure");
    if (st.approach < 0 || st.approach >= model.approachCount())
      return bad(i, "approach index out of range");
    if (!std::isfinite(st.cost) || st.cost < 0)
      return bad(i, "cost is not a finite non-negative number");
    current = next;
  }
  if (!graph.isGoal(s.data()))
    return Outcome::failure(StatusCode::INVALID_REQUEST,
                            "the plan ends with " + std::to_string(current.size()) + " of " +
                                std::to_string(n) + " components installed, not the goal");
  return Outcome::success("plan valid");
}

Outcome validatePlanPaths(const AssemblyModel& model, const Plan& plan, double resolution,
                          bool skid_steer, double max_reverse, double tolerance)
{
  using geometry::OrientedBox;
  const GoalSpec& goal = model.goal();
  const geometry::Vec2 half{goal.manipulator.footprint[0] / 2, goal.manipulator.footprint[1] / 2};
  std::vector<std::pair<std::string, OrientedBox>> fixed;
  std::vector<double> fixed_top;
  for (const ObstacleSpec& o : goal.environment.obstacles)
  {
    fixed.emplace_back(
        "obstacle " + o.id,
        OrientedBox{{o.center[0], o.center[1]}, {o.size[0] / 2, o.size[1] / 2}, o.yaw});
    fixed_top.push_back(o.height);
  }
  // The carried component passes over what is no higher than its underside.
  const double lift = goal.manipulator.carry_height;
  auto under = [&](double top) { return lift > 0.0 && top <= lift; };
  auto installed_top = [&](int c)
  { return model.component(c).center[2] + model.component(c).size[2] / 2; };
  auto box_of = [&](int c)
  {
    const Component& comp = model.component(c);
    return OrientedBox{
        {comp.center[0], comp.center[1]}, {comp.size[0] / 2, comp.size[1] / 2}, comp.yaw};
  };
  auto stored_box = [&](int c)
  {
    const Component& comp = model.component(c);
    return OrientedBox{
        {comp.storage.x, comp.storage.y}, {comp.size[0] / 2, comp.size[1] / 2}, comp.storage.yaw};
  };
  // carried >= 0: the install drive, with the component held approach_standoff ahead of the base
  // as it will be installed from `approach` (it may touch the components it joins). Every
  // component not installed is in its slot, except the carried one and `returned` (a
  // ReturnComponent's).
  auto check = [&](const std::vector<Pose2D>& path, const std::vector<int>& installed,
                   const std::string& what, int carried = -1, int approach = 0,
                   int returned = -1) -> Outcome
  {
    std::vector<int> stored;
    for (const Component& comp : model.components())
      if (comp.index != carried && comp.index != returned &&
          std::find(installed.begin(), installed.end(), comp.index) == installed.end())
        stored.push_back(comp.index);
    const double sd = goal.manipulator.approach_standoff;
    // How far a unit of yaw moves the footprint: the base's corners, or the held component's.
    double radius = std::hypot(half.x, half.y);
    if (carried >= 0)
    {
      const Component& cc = model.component(carried);
      radius = std::max(radius, sd + std::hypot(cc.size[0] / 2, cc.size[1] / 2));
    }
    // What the robot grown by g on each side (shrunk: negative) hits at p; empty when nothing.
    auto hit = [&](const Pose2D& p, double g) -> std::string
    {
      const OrientedBox robot{{p.x, p.y}, {half.x + g, half.y + g}, p.yaw};
      if (!geometry::inside(robot, goal.environment.bounds))
        return " leaves the room";
      for (const auto& [name, box] : fixed)
        if (geometry::overlap(robot, box))
          return " hits " + name;
      for (int c : installed)
        if (geometry::overlap(robot, box_of(c)))
          return " hits installed " + model.component(c).id;
      for (int c : stored)
        if (geometry::overlap(robot, stored_box(c)))
          return " hits stored " + model.component(c).id;
      if (carried < 0)
        return {};
      const Component& cc = model.component(carried);
      const double rel = cc.yaw - cc.approaches[approach].yaw;
      const OrientedBox held{
          {p.x + sd * std::cos(p.yaw), p.y + sd * std::sin(p.yaw)},
          {std::max(cc.size[0] / 2 - 0.01 + g, 0.0), std::max(cc.size[1] / 2 - 0.01 + g, 0.0)},
          p.yaw + rel};
      if (!geometry::inside(held, goal.environment.bounds))
        return ": the carried " + cc.id + " leaves the room";
      for (std::size_t f = 0; f < fixed.size(); ++f)
        if (!under(fixed_top[f]) && geometry::overlap(held, fixed[f].second))
          return ": the carried " + cc.id + " hits " + fixed[f].first;
      const std::vector<int>& joins = model.neighbours(carried);
      for (int c : installed)
        if (std::find(joins.begin(), joins.end(), c) == joins.end() && !under(installed_top(c)) &&
            geometry::overlap(held, box_of(c)))
          return ": the carried " + cc.id + " hits installed " + model.component(c).id;
      for (int c : stored)
        if (!under(model.component(c).size[2]) && geometry::overlap(held, stored_box(c)))
          return ": the carried " + cc.id + " hits stored " + model.component(c).id;
      return {};
    };
    auto failure = [&](const Pose2D& p, const std::string& why)
    {
      char buf[96];
      std::snprintf(buf, sizeof(buf), " at (%.2f, %.2f)", p.x, p.y);
      return Outcome::failure(StatusCode::INVALID_REQUEST, what + buf + why);
    };
    for (std::size_t i = 0; i + 1 < path.size() || (i == 0 && path.size() == 1); ++i)
    {
      const Pose2D& a = path[i];
      const Pose2D& b = path.size() == 1 ? path[i] : path[i + 1];
      // The motion as phases: (start pose, turn, drive) pieces, each sampled densely.
      std::vector<std::pair<Pose2D, Pose2D>> phases;
      const double dist = std::hypot(b.x - a.x, b.y - a.y);
      if (!skid_steer || dist < 1e-9)
      {
        phases.emplace_back(a, b);
      }
      else
      {
        const double dir = std::atan2(b.y - a.y, b.x - a.x);
        const bool back =
            std::cos(a.yaw - dir) < 0 && std::cos(b.yaw - dir) < 0 && dist <= max_reverse + 1e-9;
        const double heading = back ? dir + M_PI : dir;
        phases.emplace_back(a, Pose2D{a.x, a.y, heading});
        phases.emplace_back(Pose2D{a.x, a.y, heading}, Pose2D{b.x, b.y, heading});
        phases.emplace_back(Pose2D{b.x, b.y, heading}, b);
      }
      for (const auto& [from, to] : phases)
      {
        const double turn = std::remainder(to.yaw - from.yaw, 2.0 * M_PI);
        const double len = std::hypot(to.x - from.x, to.y - from.y) + std::abs(turn) * radius;
        const int steps = std::max(1, static_cast<int>(std::ceil(len / resolution)));
        auto at = [&](double t) {
          return Pose2D{from.x + t * (to.x - from.x), from.y + t * (to.y - from.y),
                        from.yaw + t * turn};
        };
        // Every pose of the phase, not only the samples: a pose grown by g covers the poses
        // within g of footprint travel, and an interval its ends do not cover is halved.
        // Overlaps of at most `tolerance` are allowed (what the drive planner's sweep check lets
        // through); the intervals are refined until the growth is PATH_FLOOR. Each sample is
        // checked once grown by the first level's g; only one that is not free so is checked
        // at its true size.
        const double d = len / steps;
        const bool between = tolerance > 0.0 && 0.5 * d > PATH_FLOOR;
        const double g0 = 0.5 * d - tolerance;
        std::vector<char> grown_free(steps + 1, 0);
        for (int k = 0; k <= steps; ++k)
        {
          const Pose2D p = at(static_cast<double>(k) / steps);
          grown_free[k] = between && hit(p, g0).empty();
          if (grown_free[k])
            continue;
          const std::string why = hit(p, -tolerance);
          if (!why.empty())
            return failure(p, why);
        }
        if (!between)
          continue;
        std::string why;
        Pose2D where;
        std::function<bool(double, double, double)> covered = [&](double t0, double t1, double dd)
        {
          if (0.5 * dd <= PATH_FLOOR)
            return true;
          const double g = 0.5 * dd - tolerance;
          if (hit(at(t0), g).empty() && hit(at(t1), g).empty())
            return true;
          const double mid = 0.5 * (t0 + t1);
          why = hit(at(mid), -tolerance);
          if (!why.empty())
          {
            where = at(mid);
            return false;
          }
          return covered(t0, mid, 0.5 * dd) && covered(mid, t1, 0.5 * dd);
        };
        for (int k = 0; k < steps; ++k)
          if (!(grown_free[k] && grown_free[k + 1]) &&
              !covered(static_cast<double>(k) / steps, static_cast<double>(k + 1) / steps, d))
            return failure(where, why);
      }
    }
    return Outcome::success();
  };
  for (std::size_t i = 0; i < plan.setup.size(); ++i)
  {
    const Outcome o = check(plan.setup[i].path, plan.initial,
                            "setup task " + std::to_string(i + 1) + " (" + plan.setup[i].type + ")",
                            -1, 0, plan.setup[i].component);
    if (!o.ok())
      return o;
  }
  for (std::size_t i = 0; i < plan.steps.size(); ++i)
  {
    const PlanStep& s = plan.steps[i];
    const std::string step = "step " + std::to_string(i + 1) + " (" + s.component_id + ")";
    Outcome o = check(s.retrieve_path, s.source, step + " retrieve drive");
    if (o.ok())
      o = check(s.install_path, s.source, step + " install drive", s.component, s.approach);
    if (!o.ok())
      return o;
  }
  return Outcome::success("every drive is collision-free");
}

}  // namespace asm_planner
