/// @file planner_node.h
/// The planner node class (planner_node.cpp: parameters, sessions, plans; planner_services.cpp:
/// the service handlers). Private to planner_node.
#pragma once

#include <asm_msgs/GetGraphStats.h>
#include <asm_msgs/PlanAssembly.h>
#include <asm_msgs/RepairStep.h>
#include <asm_msgs/Replan.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <deque>
#include <exception>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "asm_planner/outcome.h"
#include "planner_ros.h"
#include "planner_session.h"

namespace asm_planner
{
namespace node
{
/// True when `value` is one of `allowed`.
inline bool oneOf(const std::string& value, std::initializer_list<const char*> allowed)
{
  for (const char* a : allowed)
    if (value == a)
      return true;
  return false;
}

/// An INVALID_REQUEST outcome with `message`.
inline Outcome invalid(const std::string& message)
{
  return Outcome::failure(StatusCode::INVALID_REQUEST, message);
}

/// The planner node: reads parameters, translates request -> core call -> response.
class PlannerNode
{
 public:
  PlannerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

  /// Reads and checks the parameters, loads ~goal_file (when set), advertises everything.
  /// False when a parameter is invalid (the node then exits).
  bool init();

 private:
  /// Runs `work`, turning any exception into a typed outcome: a call always returns true.
  template <typename Response, typename Work>
  bool serve(const char* service, Response& res, Work work);

  /// Advertises `handler` as service `name`, with ~busy true while it runs.
  template <class Request, class Response>
  ros::ServiceServer advertiseBusy(const std::string& name,
                                   bool (PlannerNode::*handler)(Request&, Response&))
  {
    return pnh_.advertiseService<Request, Response>(name,
                                                    [this, handler](Request& req, Response& res)
                                                    {
                                                      const BusyFlag busy(busy_pub_);
                                                      return (this->*handler)(req, res);
                                                    });
  }

  /// ~busy (latched std_msgs/Bool): true from the start of a request to its response, so that
  /// a simulator can hold its clock while the planner works (asm_sim's ~pause_while_planning).
  class BusyFlag
  {
   public:
    explicit BusyFlag(ros::Publisher& pub) : pub_(pub) { publish(true); }
    ~BusyFlag() { publish(false); }
    BusyFlag(const BusyFlag&) = delete;
    BusyFlag& operator=(const BusyFlag&) = delete;

   private:
    void publish(bool busy)
    {
      std_msgs::Bool m;
      m.data = busy;
      pub_.publish(m);
    }
    ros::Publisher& pub_;
  };

  bool onPlan(asm_msgs::PlanAssembly::Request& req, asm_msgs::PlanAssembly::Response& res);
  bool onRepair(asm_msgs::RepairStep::Request& req, asm_msgs::RepairStep::Response& res);
  bool onReplan(asm_msgs::Replan::Request& req, asm_msgs::Replan::Response& res);
  bool onGraphStats(asm_msgs::GetGraphStats::Request& req, asm_msgs::GetGraphStats::Response& res);

  /// Parses a goal (file or inline YAML) and returns its session, new or kept.
  Outcome openGoal(const std::string& file, const std::string& yaml, const std::string& cost_model,
                   const std::string& internal_rule, std::shared_ptr<GoalSession>& session,
                   std::vector<std::string>& errors);
  /// Search options from the request's choices, the node's parameters and the goal.
  SearchOptions searchOptions(const GoalSpec& goal, const std::string& graph,
                              const std::string& search) const;
  Outcome checkTimeLimit(double time_limit) const;
  /// The plan named `id`, or ("" only) the latest plan; nullptr with UNKNOWN_PLAN otherwise.
  const IssuedPlan* findPlan(const std::string& id, Outcome& error) const;
  /// The session of plan `id` ("": the latest plan's, else the ~goal_file's).
  std::shared_ptr<GoalSession> findSession(const std::string& id, Outcome& error) const;
  /// PlanAssembly with a plan_file: reads it for the session's goal, checks that it starts from
  /// the empty structure with the session's cost model, validates its edges and (motion) its
  /// drives, and issues it (INVALID_REQUEST naming the file and the problem otherwise).
  Outcome registerPlanFile(const std::string& path, const std::shared_ptr<GoalSession>& session,
                           const SearchOptions& options, asm_msgs::PlanAssembly::Response& res);
  /// Validates a plan with the core validator, stores it under a new id and shows it.
  Outcome issue(const Plan& plan, const std::shared_ptr<GoalSession>& session,
                const SearchOptions& options, const std::string& parent_id,
                asm_msgs::AssemblyPlan& msg);
  /// Publishes the session's frames and markers (with `plan` when not null).
  void show(const std::shared_ptr<GoalSession>& session, const Plan* plan);
  void forgetOldPlans();

  ros::NodeHandle nh_, pnh_;
  std::vector<ros::ServiceServer> services_;
  ros::Publisher markers_pub_, busy_pub_;
  tf2_ros::StaticTransformBroadcaster frames_;

  // Parameters (see config/planner.yaml).
  std::string goal_file_, cost_model_ = "proxy", graph_, search_, internal_rule_;
  double max_time_limit_ = 600.0;
  int max_plans_ = 100;
  int count_max_states_ = 5000000;
  GoalOverrides overrides_;  ///< ~seed and the ~weights/* that are set
  double weight_ = 1.0;      ///< ~weight: weighted A* (1: optimal)
  bool anytime_ = false;     ///< ~anytime: restart with smaller weights while time is left
  double replan_escalate_after_ = 0.0;  ///< ~replan_escalate_after (SearchOptions::escalate_after)
  bool replan_dead_ends_ = true;        ///< ~replan_dead_ends (SearchOptions::dead_ends)
  /// ~replan_max_evaluations (SearchOptions::max_evaluations of re-plans)
  uint64_t replan_max_evaluations_ = 0;
  /// ~replan_lattice_max_evaluations: the lattice re-plans' (0: replan_max_evaluations_)
  uint64_t replan_lattice_max_evaluations_ = 0;
  /// ~replan_base_fallback_after (SearchOptions::base_fallback_after)
  double replan_base_fallback_after_ = 0.0;
  /// ~replan_lattice_time_limit: s the lattice fallback of a re-plan gets (0: the request's)
  double replan_lattice_time_limit_ = 0.0;
  int threads_ = 1;  ///< ~threads: lazy motion edges evaluated together
  bool publish_markers_ = true;

  std::map<std::string, std::shared_ptr<GoalSession>> sessions_;
  std::shared_ptr<GoalSession> startup_session_;  ///< ~goal_file's
  std::shared_ptr<GoalSession> shown_;            ///< whose frames are published
  std::map<std::string, IssuedPlan> plans_;
  std::deque<std::string> order_;  ///< plan ids, oldest first
  std::string latest_;
  uint64_t next_id_ = 1;
};

template <typename Response, typename Work>
bool PlannerNode::serve(const char* service, Response& res, Work work)
{
  Outcome outcome;
  try
  {
    outcome = work();
  }
  catch (const std::exception& e)
  {
    outcome = invalid(std::string("internal error while serving the request: ") + e.what());
  }
  catch (...)
  {
    outcome = invalid("internal error while serving the request: unknown exception");
  }
  res.outcome = toOutcomeMsg(outcome);
  if (outcome.ok())
    ROS_INFO("%s: %s", service, outcome.message.c_str());
  else
    ROS_WARN("%s: %s: %s", service, statusName(outcome.code), outcome.message.c_str());
  return true;
}

}  // namespace node
}  // namespace asm_planner
