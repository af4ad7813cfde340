/// @file ros_planner.h
/// The core's PlannerInterface as a client of planner_node's services (plan, repair, replan,
/// graph_stats). It tracks the plan id the step indices refer to and maps component ids to
/// indices. When the planner's services are missing it waits up to a timeout and answers TIMEOUT
/// with a "planner unavailable" message; the next call waits again, so it resumes when the
/// planner is back.
#pragma once

#include <string>

#include <asm_msgs/AssemblyPlan.h>
#include <asm_msgs/PlanAssembly.h>
#include <ros/ros.h>

#include "asm_executive/planner_interface.h"
#include "ros_conversions.h"

namespace asm_executive
{
/// Service names and limits of the planner client.
struct RosPlannerOptions
{
  std::string plan_service = "planner_node/plan";
  std::string repair_service = "planner_node/repair";
  std::string replan_service = "planner_node/replan";
  std::string stats_service = "planner_node/graph_stats";
  double timeout = 10.0;     ///< s to wait for a missing service (~planner_timeout)
  double time_limit = 30.0;  ///< s: time_limit of plan and replan requests
};

/// planner_node client.
class RosPlanner : public PlannerInterface
{
 public:
  /// A client of `options`' services; it fills `components` from every plan it receives.
  RosPlanner(const RosPlannerOptions& options, ComponentMap& components);

  /// Calls `plan` (waiting for the service up to the timeout). On SUCCESS the plan becomes the
  /// current one and `plan` is filled. `unavailable` tells a missing planner from a planner that
  /// answered without a plan.
  OutcomeCode plan(asm_msgs::PlanAssembly::Request request, PlanData& plan, std::string& message,
                   bool& unavailable);
  RepairAnswer repair(int step, const Failure& failure) override;
  ReplanAnswer replan(const ReplanQuery& query) override;

  /// The id of the current plan ("" before the first).
  const std::string& planId() const { return plan_id_; }
  /// True when the last call found no planner.
  bool lastUnavailable() const { return last_unavailable_; }
  /// Repair requests sent so far.
  int repairCalls() const { return repair_calls_; }
  /// Re-plan requests sent so far.
  int replanCalls() const { return replan_calls_; }

 private:
  /// Waits for `service`; false (with `message`) after the timeout.
  bool waitFor(const std::string& service, std::string& message);
  /// Makes `plan` current: learns its components (and, once, the goal's pick poses).
  void adopt(const asm_msgs::AssemblyPlan& plan);
  /// Re-sends the last plan request (the planner was restarted and forgot plan_id_); true when
  /// it gave a plan, now adopted.
  bool registerGoalAgain();

  RosPlannerOptions options_;
  ComponentMap& components_;
  std::string plan_id_;
  /// The last plan request: re-sent when a restarted planner no longer knows plan_id_.
  asm_msgs::PlanAssembly::Request last_request_;
  bool have_request_ = false;
  bool have_picks_ = false;
  bool last_unavailable_ = false;
  int repair_calls_ = 0;
  int replan_calls_ = 0;
};

}  // namespace asm_executive
