#include "asm_planner/cost_models.h"

#include <algorithm>
#include <limits>

#include "asm_planner/drive_planner.h"
#include "geometry2d.h"

namespace asm_planner
{
Pose2D positionPose(const AssemblyModel& model, int position)
{
  if (position < 0)
    return model.goal().manipulator.start;
  const int k = model.approachCount();
  return model.component(position / k).approaches[position % k];
}

GeometricProxyCost::GeometricProxyCost(const AssemblyModel& model) : model_(model)
{
  const int n = model.size();
  const int k = model.approachCount();
  nearest_to_storage_.assign(n, std::numeric_limits<double>::infinity());
  lower_bound_.assign(n, 0.0);
  install_bound_.assign(n, 0.0);
  for (int c = 0; c < n; ++c)
  {
    const Pose2D& pick = model.component(c).pick;
    double best = distance(model.goal().manipulator.start, pick);
    for (int p = 0; p < n * k; ++p)
      if (p / k != c)
        best = std::min(best, distance(positionPose(model, p), pick));
    nearest_to_storage_[c] = best;
    double to_install = std::numeric_limits<double>::infinity();
    for (const Pose2D& a : model.component(c).approaches)
      to_install = std::min(to_install, distance(pick, a));
    install_bound_[c] = to_install + model.goal().planner.manipulation_cost;
    lower_bound_[c] = best + install_bound_[c];
  }

  const GoalSpec& goal = model.goal();
  const geometry::Vec2 half{goal.manipulator.footprint[0] / 2, goal.manipulator.footprint[1] / 2};
  approach_blocked_.assign(static_cast<std::size_t>(n) * k, "");
  for (int p = 0; p < n * k; ++p)
  {
    const Pose2D pose = positionPose(model, p);
    const geometry::OrientedBox robot{{pose.x, pose.y}, half, pose.yaw};
    std::string& why = approach_blocked_[p];
    const std::string where = "InstallComponent: approach pose " + std::to_string(p % k) + " of " +
                              model.component(p / k).id + " at (" + std::to_string(pose.x) + ", " +
                              std::to_string(pose.y) + ")";
    if (!geometry::inside(robot, goal.environment.bounds))
    {
      why = where + " is outside the room";
      continue;
    }
    for (const ObstacleSpec& o : goal.environment.obstacles)
    {
      if (geometry::overlap(robot,
                            geometry::OrientedBox{
                                {o.center[0], o.center[1]}, {o.size[0] / 2, o.size[1] / 2}, o.yaw}))
      {
        why = where + " overlaps obstacle " + o.id;
        break;
      }
    }
  }
}

double GeometricProxyCost::retrieveLowerBound(int from_position, int component) const
{
  if (from_position == ANY_POSITION)
    return nearest_to_storage_[component];
  return distance(positionPose(model_, from_position), model_.component(component).pick);
}

double GeometricProxyCost::retrieveLowerBoundFromPose(const Pose2D& pose, int component) const
{
  return distance(pose, model_.component(component).pick);
}

EdgeCost EdgeCostModel::evaluateDrive(const Word*, const Pose2D& from, const Pose2D& to, int,
                                      const StructureOffset&)
{
  EdgeCost e;
  e.retrieve_path = {from, to};
  e.drive_to_storage = distance(from, to);
  e.cost = e.drive_to_storage;
  return e;
}

EdgeCost EdgeCostModel::evaluateRetrace(const Word*, const Pose2D& from,
                                        const std::vector<Pose2D>& drive, int, int,
                                        const StructureOffset&)
{
  EdgeCost e;
  e.retrieve_path = retracePath(from, drive, DriveOptions().max_reverse);
  e.feasible = !e.retrieve_path.empty();
  if (!e.feasible)
    e.reason = "no drive to retrace";
  for (std::size_t i = 1; i < e.retrieve_path.size(); ++i)
    e.drive_to_storage += distance(e.retrieve_path[i - 1], e.retrieve_path[i]);
  e.cost = e.drive_to_storage;
  return e;
}

EdgeCost GeometricProxyCost::evaluate(const EdgeQuery& q)
{
  const Component& comp = model_.component(q.component);
  EdgeCost e;
  const std::string& blocked = approach_blocked_[q.component * model_.approachCount() + q.approach];
  if (!blocked.empty())
  {
    e.feasible = false;
    e.failed_subtask = "InstallComponent";
    e.reason = blocked;
    e.lasting = true;  // blocked whatever is installed
    return e;
  }
  if (q.carrying && q.from_pose)
  {
    e.drive_to_install = distance(*q.from_pose, comp.approaches[q.approach]);
  }
  else
  {
    const Pose2D from = q.from_pose ? *q.from_pose : positionPose(model_, q.from_position);
    e.drive_to_storage = q.from_position == ANY_POSITION && !q.from_pose
                             ? nearest_to_storage_[q.component]
                             : distance(from, comp.pick);
    e.drive_to_install = distance(comp.pick, comp.approaches[q.approach]);
  }
  e.manipulation = model_.goal().planner.manipulation_cost;
  e.cost = e.drive_to_storage + e.drive_to_install + e.manipulation;
  return e;
}

EdgeCost RandomCost::evaluate(const EdgeQuery& q)
{
  uint64_t h = hashState(q.source, words_) ^ (uint64_t(seed_) * 0x9e3779b97f4a7c15ull);
  for (int v : {q.component, q.approach, q.from_position})
  {
    h ^= static_cast<uint64_t>(static_cast<int64_t>(v)) + 0x632be59bd9b4e019ull + (h << 6) +
         (h >> 2);
    h = (h ^ (h >> 31)) * 0xd6e8feb86659fd93ull;
  }
  EdgeCost e;
  e.cost = 1.0 + static_cast<double>(h >> 11) / static_cast<double>(uint64_t(1) << 53);
  e.manipulation = e.cost;
  return e;
}

}  // namespace asm_planner
