/// @file ros_planner.cpp
/// planner_node service client.
#include "ros_planner.h"

#include <asm_msgs/GetGraphStats.h>
#include <asm_msgs/RepairStep.h>
#include <asm_msgs/Replan.h>

namespace asm_executive
{
RosPlanner::RosPlanner(const RosPlannerOptions& options, ComponentMap& components)
    : options_(options), components_(components)
{
}

bool RosPlanner::waitFor(const std::string& service, std::string& message)
{
  const std::string resolved = ros::names::resolve(service);
  if (ros::service::exists(resolved, false))
  {
    last_unavailable_ = false;
    return true;
  }
  ROS_WARN("executive: waiting up to %.1f s for the planner service %s", options_.timeout,
           resolved.c_str());
  if (ros::service::waitForService(resolved, ros::Duration(options_.timeout)))
  {
    last_unavailable_ = false;
    return true;
  }
  last_unavailable_ = true;
  message = "planner unavailable: " + resolved + " did not appear within " +
            std::to_string(options_.timeout) + " s (PLANNER_UNAVAILABLE)";
  ROS_ERROR("executive: %s", message.c_str());
  return false;
}

bool RosPlanner::registerGoalAgain()
{
  if (!have_request_)
    return false;
  ROS_WARN("executive: the planner does not know %s (restarted?): planning the goal again",
           plan_id_.c_str());
  asm_msgs::PlanAssembly again;
  again.request = last_request_;
  if (!ros::service::call(ros::names::resolve(options_.plan_service), again) ||
      again.response.outcome.code != asm_msgs::Outcome::SUCCESS)
    return false;
  adopt(again.response.plan);
  return true;
}

void RosPlanner::adopt(const asm_msgs::AssemblyPlan& plan)
{
  plan_id_ = plan.plan_id;
  components_.learn(plan);
  if (have_picks_)
    return;
  asm_msgs::GetGraphStats stats;
  stats.request.plan_id = plan.plan_id;
  if (ros::service::exists(ros::names::resolve(options_.stats_service), false) &&
      ros::service::call(ros::names::resolve(options_.stats_service), stats) &&
      stats.response.outcome.code == asm_msgs::Outcome::SUCCESS)
  {
    for (const asm_msgs::Component& c : stats.response.components)
    {
      components_.add(c.index, c.id);
      components_.setPick(c.index, fromPose(c.pick));
    }
    have_picks_ = true;
  }
}

OutcomeCode RosPlanner::plan(asm_msgs::PlanAssembly::Request request, PlanData& plan,
                             std::string& message, bool& unavailable)
{
  unavailable = false;
  if (!waitFor(options_.plan_service, message))
  {
    unavailable = true;
    return OutcomeCode::TIMEOUT;
  }
  if (request.time_limit <= 0.0)
    request.time_limit = options_.time_limit;
  last_request_ = request;
  have_request_ = true;
  asm_msgs::PlanAssembly srv;
  srv.request = request;
  if (!ros::service::call(ros::names::resolve(options_.plan_service), srv))
  {
    unavailable = last_unavailable_ = true;
    message = "planner unavailable: the plan call failed (PLANNER_UNAVAILABLE)";
    return OutcomeCode::TIMEOUT;
  }
  const asm_msgs::Outcome& o = srv.response.outcome;
  message = o.name + ": " + o.message;
  for (const std::string& e : srv.response.goal_errors)
    message += "\n  " + e;
  if (o.code != asm_msgs::Outcome::SUCCESS)
    return outcomeFromCode(o.code);
  adopt(srv.response.plan);
  plan = fromPlan(srv.response.plan, components_);
  return OutcomeCode::SUCCESS;
}

RepairAnswer RosPlanner::repair(int step, const Failure& failure)
{
  ++repair_calls_;
  RepairAnswer answer;
  if (!waitFor(options_.repair_service, answer.message))
  {
    answer.code = OutcomeCode::TIMEOUT;
    return answer;
  }
  asm_msgs::RepairStep srv;
  srv.request.plan_id = plan_id_;
  srv.request.step = step;
  srv.request.failure = toFailureReport(failure);
  if (!ros::service::call(ros::names::resolve(options_.repair_service), srv))
  {
    last_unavailable_ = true;
    answer.code = OutcomeCode::TIMEOUT;
    answer.message = "planner unavailable: the repair call failed (PLANNER_UNAVAILABLE)";
    return answer;
  }
  const asm_msgs::Outcome& o = srv.response.outcome;
  answer.code = outcomeFromCode(o.code);
  answer.message = o.name + ": " + o.message;
  ROS_INFO("executive: repair of step %d of %s: %s", step, plan_id_.c_str(),
           answer.message.c_str());
  if (o.code == asm_msgs::Outcome::UNKNOWN_PLAN)
  {
    // A restarted planner has forgotten the plan: its steps cannot be repaired, but a re-plan
    // from the current state (which re-registers the goal) can go on.
    answer.code = OutcomeCode::NO_REPAIR;
    answer.message += " (the planner was restarted: re-planning)";
    return answer;
  }
  if (answer.code != OutcomeCode::SUCCESS)
    return answer;
  const asm_msgs::AssemblyPlan& plan = srv.response.plan;
  if (step < 0 || step >= static_cast<int>(plan.steps.size()))
  {
    answer.code = OutcomeCode::INVALID_REQUEST;
    answer.message = "the repaired plan " + plan.plan_id + " has no step " + std::to_string(step);
    return answer;
  }
  adopt(plan);
  answer.step = fromStep(plan.steps[static_cast<std::size_t>(step)], components_);
  for (std::size_t i = static_cast<std::size_t>(step) + 1; i < plan.steps.size(); ++i)
    answer.following.push_back(fromStep(plan.steps[i], components_));
  return answer;
}

ReplanAnswer RosPlanner::replan(const ReplanQuery& query)
{
  ++replan_calls_;
  ReplanAnswer answer;
  if (!waitFor(options_.replan_service, answer.message))
  {
    answer.code = OutcomeCode::TIMEOUT;
    return answer;
  }
  asm_msgs::Replan srv;
  auto& r = srv.request;
  r.plan_id = plan_id_;
  r.installed = components_.ids(query.installed);
  r.robot_pose_known = query.has_robot_pose;
  if (query.has_robot_pose)
    r.robot_pose = toPose(query.robot_pose);
  r.carried = components_.id(query.carried);
  r.braced = components_.id(query.braced);
  for (const ImpassableEdge& e : query.impassable)
  {
    asm_msgs::ImpassableEdge m;
    m.state = components_.ids(e.state);
    m.component = components_.id(e.component);
    m.approach = e.approach;
    r.impassable.push_back(m);
  }
  for (const Obstacle& o : query.obstacles)
    r.obstacles.push_back(toObstacle(o));
  for (const Pose2D& p : query.retrace)
    r.retrace.push_back(toPose(p));
  r.retrace_approach = query.retrace_approach;
  r.structure_offset.x = query.structure_dx;
  r.structure_offset.y = query.structure_dy;
  r.time_limit = options_.time_limit;
  r.setup_only = query.setup_only;
  // A second attempt only when a restarted planner no longer knows the plan and the goal could
  // be registered with it again.
  for (int attempt = 0;; ++attempt)
  {
    if (!ros::service::call(ros::names::resolve(options_.replan_service), srv))
    {
      last_unavailable_ = true;
      answer.code = OutcomeCode::TIMEOUT;
      answer.message = "planner unavailable: the replan call failed (PLANNER_UNAVAILABLE)";
      return answer;
    }
    if (attempt > 0 || srv.response.outcome.code != asm_msgs::Outcome::UNKNOWN_PLAN ||
        !registerGoalAgain())
      break;
    r.plan_id = plan_id_;
  }
  const asm_msgs::Outcome& o = srv.response.outcome;
  answer.code = outcomeFromCode(o.code);
  answer.message = o.name + ": " + o.message;
  const asm_msgs::PlanStatistics& work = srv.response.plan.statistics;
  ROS_INFO("executive: %s from %s: %s (%llu edge evaluations, %llu of them cached, %.1f s)",
           query.setup_only ? "setup tasks" : "re-plan", plan_id_.c_str(), answer.message.c_str(),
           static_cast<unsigned long long>(work.edges_evaluated + work.edges_reused),
           static_cast<unsigned long long>(work.edges_reused), work.planning_time);
  for (const asm_msgs::SetupTask& t : srv.response.safe_setup)
    answer.safe_setup.push_back(fromSetupTask(t, components_));
  if (answer.code != OutcomeCode::SUCCESS || query.setup_only)
    return answer;
  adopt(srv.response.plan);
  const PlanData plan = fromPlan(srv.response.plan, components_);
  answer.setup = plan.setup;
  answer.steps = plan.steps;
  return answer;
}

}  // namespace asm_executive
