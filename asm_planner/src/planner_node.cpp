// rosrun asm_planner planner_node [_goal_file:=GOAL.yaml] [_cost_model:=proxy|motion] ...
// The planner's ROS shell: services plan, repair, replan, graph_stats; latched markers; static
// frames world -> structure and world -> storage. Every planning decision is asm_planner_core's.
#include <asm_msgs/GetGraphStats.h>
#include <asm_msgs/PlanAssembly.h>
#include <asm_msgs/RepairStep.h>
#include <asm_msgs/Replan.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <string>

#include "asm_planner/goal_parser.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/plan_validator.h"
#include "asm_planner/recovery.h"
#include "planner_ros.h"
#include "planner_session.h"

namespace asm_planner
{
namespace node
{
// The message constants are the core's status codes.
#define ASM_SAME_CODE(NAME)                                                    \
  static_assert(asm_msgs::Outcome::NAME == static_cast<int>(StatusCode::NAME), \
                "asm_msgs/Outcome." #NAME " differs from asm_planner::StatusCode::" #NAME)
ASM_SAME_CODE(SUCCESS);
ASM_SAME_CODE(INFEASIBLE);
ASM_SAME_CODE(INVALID_GOAL);
ASM_SAME_CODE(NO_REPAIR);
ASM_SAME_CODE(IMPASSABLE);
ASM_SAME_CODE(UNKNOWN_PLAN);
ASM_SAME_CODE(INVALID_REQUEST);
ASM_SAME_CODE(TIMEOUT);
#undef ASM_SAME_CODE

namespace
{
bool oneOf(const std::string& value, std::initializer_list<const char*> allowed)
{
  for (const char* a : allowed)
    if (value == a)
      return true;
  return false;
}

Outcome invalid(const std::string& message)
{
  return Outcome::failure(StatusCode::INVALID_REQUEST, message);
}
}  // namespace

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
  /// Validates a plan with the core validator, stores it under a new id and shows it.
  Outcome issue(const Plan& plan, const std::shared_ptr<GoalSession>& session,
                const SearchOptions& options, const std::string& parent_id,
                asm_msgs::AssemblyPlan& msg);
  /// Publishes the session's frames and markers (with `plan` when not null).
  void show(const std::shared_ptr<GoalSession>& session, const Plan* plan);
  void forgetOldPlans();

  ros::NodeHandle nh_, pnh_;
  std::vector<ros::ServiceServer> services_;
  ros::Publisher markers_pub_;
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
  int threads_ = 1;                     ///< ~threads: lazy motion edges evaluated together
  bool publish_markers_ = true;

  std::map<std::string, std::shared_ptr<GoalSession>> sessions_;
  std::shared_ptr<GoalSession> startup_session_;  ///< ~goal_file's
  std::shared_ptr<GoalSession> shown_;            ///< whose frames are published
  std::map<std::string, IssuedPlan> plans_;
  std::deque<std::string> order_;  ///< plan ids, oldest first
  std::string latest_;
  uint64_t next_id_ = 1;
};

bool PlannerNode::init()
{
  pnh_.param<std::string>("goal_file", goal_file_, "");
  pnh_.param<std::string>("cost_model", cost_model_, "proxy");
  pnh_.param<std::string>("graph", graph_, "");
  pnh_.param<std::string>("search", search_, "");
  pnh_.param<std::string>("internal_rule", internal_rule_, "");
  pnh_.param("seed", overrides_.seed, -1);
  pnh_.param("max_time_limit", max_time_limit_, 600.0);
  pnh_.param("max_plans", max_plans_, 100);
  pnh_.param("count_max_states", count_max_states_, 5000000);
  pnh_.param("publish_markers", publish_markers_, true);
  pnh_.param("drive_margin", overrides_.drive_margin, false);
  pnh_.param("weight", weight_, 1.0);
  pnh_.param("anytime", anytime_, false);
  pnh_.param("threads", threads_, 1);
  pnh_.param("replan_escalate_after", replan_escalate_after_, 0.0);
  if (!std::isfinite(weight_) || weight_ < 1.0 || weight_ > MAX_WEIGHT)
  {
    ROS_FATAL("~weight must be a number between 1 and %g (got %g)", MAX_WEIGHT, weight_);
    return false;
  }
  if (!(replan_escalate_after_ >= 0.0 && replan_escalate_after_ < 1.0))
  {
    ROS_FATAL("~replan_escalate_after must be a number in [0, 1) (got %g)", replan_escalate_after_);
    return false;
  }
  if (threads_ < 1 || threads_ > 64)
  {
    ROS_FATAL("~threads must be between 1 and 64 (got %d)", threads_);
    return false;
  }
  for (const char* w : {"manipulation_cost", "clearance_soft", "clearance_weight", "brace_cost",
                        "reposition_cost", "misalignment"})
  {
    double v;
    if (pnh_.getParam(std::string("weights/") + w, v))
    {
      if (!std::isfinite(v) || (v < 0 && std::string(w) != "manipulation_cost"))
      {
        ROS_FATAL("~weights/%s must be a finite number >= 0 (got %g)", w, v);
        return false;
      }
      if (v >= 0)
        overrides_.weights[w] = v;
    }
  }
  std::string bad;
  if (!oneOf(cost_model_, {"proxy", "motion"}))
    bad = "~cost_model must be proxy or motion, not '" + cost_model_ + "'";
  else if (!oneOf(graph_, {"", "base", "extended"}))
    bad = "~graph must be \"\", base or extended, not '" + graph_ + "'";
  else if (!oneOf(search_, {"", "lazy", "eager"}))
    bad = "~search must be \"\", lazy or eager, not '" + search_ + "'";
  else if (!oneOf(internal_rule_, {"", "unreachable", "closed_cell", "none"}))
    bad = "~internal_rule must be \"\", unreachable, closed_cell or none, not '" + internal_rule_ +
          "'";
  else if (overrides_.seed < -1)
    bad = "~seed must be -1 (the goal's) or a non-negative integer";
  else if (!(max_time_limit_ > 0) || !std::isfinite(max_time_limit_))
    bad = "~max_time_limit must be a positive number of seconds";
  else if (max_plans_ < 1 || count_max_states_ < 0)
    bad = "~max_plans must be >= 1 and ~count_max_states >= 0";
  if (!bad.empty())
  {
    ROS_FATAL("%s", bad.c_str());
    return false;
  }

  markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  if (!goal_file_.empty())
  {
    std::vector<std::string> errors;
    const Outcome o =
        openGoal(goal_file_, "", cost_model_, internal_rule_, startup_session_, errors);
    if (o.ok())
    {
      show(startup_session_, nullptr);
      ROS_INFO("planner_node: goal '%s' (%d components) from %s, cost model %s",
               startup_session_->goal.name.c_str(), startup_session_->model->size(),
               goal_file_.c_str(), cost_model_.c_str());
    }
    else
    {
      for (const std::string& e : errors)
        ROS_ERROR("%s", e.c_str());
      ROS_ERROR("planner_node: ~goal_file is not usable (%s); goals must come with each request",
                o.message.c_str());
    }
  }
  services_.push_back(pnh_.advertiseService("plan", &PlannerNode::onPlan, this));
  services_.push_back(pnh_.advertiseService("repair", &PlannerNode::onRepair, this));
  services_.push_back(pnh_.advertiseService("replan", &PlannerNode::onReplan, this));
  services_.push_back(pnh_.advertiseService("graph_stats", &PlannerNode::onGraphStats, this));
  ROS_INFO("planner_node: ready (services %s/{plan,repair,replan,graph_stats})",
           pnh_.getNamespace().c_str());
  return true;
}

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

Outcome PlannerNode::openGoal(const std::string& file, const std::string& yaml,
                              const std::string& cost_model, const std::string& internal_rule,
                              std::shared_ptr<GoalSession>& session,
                              std::vector<std::string>& errors)
{
  GoalSpec goal;
  const Outcome read = readGoal(file, yaml, overrides_, internal_rule, goal, errors);
  if (!read.ok())
    return read;
  const std::string key = sessionKey(goal, cost_model);
  auto found = sessions_.find(key);
  if (found != sessions_.end())
  {
    session = found->second;
    return Outcome::success("goal '" + goal.name + "' (kept from an earlier request)");
  }
  session = makeSession(goal, cost_model, overrides_);
  sessions_[key] = session;
  return Outcome::success("goal '" + goal.name + "' loaded");
}

SearchOptions PlannerNode::searchOptions(const GoalSpec& goal, const std::string& graph,
                                         const std::string& search) const
{
  const std::string g = !graph.empty() ? graph : !graph_.empty() ? graph_ : goal.planner.graph;
  const std::string m = !search.empty() ? search : !search_.empty() ? search_ : goal.planner.search;
  SearchOptions o;
  o.graph = g == "base" ? GraphKind::BASE : GraphKind::EXTENDED;
  o.mode = m == "eager" ? SearchMode::EAGER : SearchMode::LAZY;
  o.seed = goal.planner.seed;
  o.time_limit = goal.planner.time_limit;
  o.weight = weight_;
  o.anytime = anytime_;
  o.threads = threads_;
  return o;
}

Outcome PlannerNode::checkTimeLimit(double time_limit) const
{
  if (!std::isfinite(time_limit) || time_limit <= 0)
    return invalid("time_limit must be a positive number of seconds (got " +
                   std::to_string(time_limit) + ")");
  if (time_limit > max_time_limit_)
    return invalid("time_limit " + std::to_string(time_limit) + " s exceeds ~max_time_limit (" +
                   std::to_string(max_time_limit_) + " s)");
  return Outcome::success();
}

const IssuedPlan* PlannerNode::findPlan(const std::string& id, Outcome& error) const
{
  const std::string& name = id.empty() ? latest_ : id;
  auto it = plans_.find(name);
  if (it != plans_.end())
    return &it->second;
  if (id.empty())
    error = Outcome::failure(StatusCode::UNKNOWN_PLAN, "no plan has been issued yet");
  else
    error = Outcome::failure(StatusCode::UNKNOWN_PLAN,
                             "unknown plan id '" + id + "' (this node issued " +
                                 std::to_string(next_id_ - 1) + " plans and keeps the latest " +
                                 std::to_string(max_plans_) + ")");
  return nullptr;
}

std::shared_ptr<GoalSession> PlannerNode::findSession(const std::string& id, Outcome& error) const
{
  if (const IssuedPlan* p = findPlan(id, error))
    return p->session;
  if (id.empty() && startup_session_)
    return startup_session_;
  if (id.empty())
    error = Outcome::failure(StatusCode::UNKNOWN_PLAN,
                             "no plan has been issued yet and no ~goal_file is loaded");
  return nullptr;
}

Outcome PlannerNode::issue(const Plan& plan, const std::shared_ptr<GoalSession>& session,
                           const SearchOptions& options, const std::string& parent_id,
                           asm_msgs::AssemblyPlan& msg)
{
  const Outcome valid = validatePlan(*session->graph, plan);
  if (!valid.ok())
    return Outcome::failure(StatusCode::INFEASIBLE,
                            "internal error: the plan failed validation: " + valid.message);
  const std::string id = "plan_" + std::to_string(next_id_++);
  plans_[id] = IssuedPlan{plan, session, options};
  order_.push_back(id);
  latest_ = id;
  forgetOldPlans();
  const asm_msgs::PlanStatistics stats = msg.statistics;
  msg = toPlanMsg(plan, *session->model);
  msg.header.stamp = ros::Time::now();
  msg.plan_id = id;
  msg.parent_id = parent_id;
  msg.statistics = stats;
  show(session, &plans_[id].plan);
  return Outcome::success(id + ": " + std::to_string(plan.steps.size()) + " steps, " +
                          std::to_string(plan.setup.size()) + " setup tasks, cost " +
                          std::to_string(plan.cost));
}

void PlannerNode::forgetOldPlans()
{
  while (static_cast<int>(order_.size()) > max_plans_)
  {
    plans_.erase(order_.front());
    order_.pop_front();
  }
  // A session no plan refers to is dropped, unless it is the ~goal_file's or on show.
  for (auto it = sessions_.begin(); it != sessions_.end();)
  {
    const bool used = it->second == startup_session_ || it->second == shown_ ||
                      std::any_of(plans_.begin(), plans_.end(),
                                  [&](const auto& p) { return p.second.session == it->second; });
    it = used ? std::next(it) : sessions_.erase(it);
  }
}

void PlannerNode::show(const std::shared_ptr<GoalSession>& session, const Plan* plan)
{
  const ros::Time now = ros::Time::now();
  if (session != shown_)
  {
    frames_.sendTransform(staticFrames(session->goal, now));
    shown_ = session;
  }
  if (publish_markers_)
    markers_pub_.publish(makeMarkers(*session->model, session->observedObstacles(), plan, now));
}

bool PlannerNode::onPlan(asm_msgs::PlanAssembly::Request& req,
                         asm_msgs::PlanAssembly::Response& res)
{
  return serve(
      "plan", res,
      [&]() -> Outcome
      {
        if (!oneOf(req.graph, {"", "base", "extended"}))
          return invalid("graph must be \"\", base or extended, not '" + req.graph + "'");
        if (!oneOf(req.search, {"", "lazy", "eager"}))
          return invalid("search must be \"\", lazy or eager, not '" + req.search + "'");
        if (!oneOf(req.cost_model, {"", "proxy", "motion"}))
          return invalid("cost_model must be \"\", proxy or motion, not '" + req.cost_model + "'");
        if (!oneOf(req.internal_rule, {"", "unreachable", "closed_cell", "none"}))
          return invalid("internal_rule must be \"\", unreachable, closed_cell or none, not '" +
                         req.internal_rule + "'");
        const Outcome limit = checkTimeLimit(req.time_limit);
        if (!limit.ok())
          return limit;
        if (!req.goal_file.empty() && !req.goal_yaml.empty())
          return invalid("give goal_file or goal_yaml, not both");
        const std::string cost = req.cost_model.empty() ? cost_model_ : req.cost_model;
        const std::string rule = req.internal_rule.empty() ? internal_rule_ : req.internal_rule;
        std::shared_ptr<GoalSession> s;
        if (req.goal_file.empty() && req.goal_yaml.empty())
        {
          if (goal_file_.empty())
            return Outcome::failure(StatusCode::INVALID_GOAL,
                                    "no goal: give goal_file or goal_yaml, or set ~goal_file");
          const Outcome o = openGoal(goal_file_, "", cost, rule, s, res.goal_errors);
          if (!o.ok())
            return o;
        }
        else
        {
          const Outcome o = openGoal(req.goal_file, req.goal_yaml, cost, rule, s, res.goal_errors);
          if (!o.ok())
            return o;
        }
        SearchOptions options = searchOptions(s->goal, req.graph, req.search);
        options.time_limit = req.time_limit;
        const uint64_t computed = s->computed(), reused = s->reused();
        AssemblyPlanner planner(*s->graph, s->costs(), s->optimistic());
        planner.setup(options);
        const PlanResult r = planner.solve();
        if (!r.outcome.ok())
          return r.outcome;
        res.plan.statistics = toStatisticsMsg(r.stats);
        res.plan.statistics.edges_evaluated =
            s->motion ? s->computed() - computed : r.stats.edges_evaluated;
        res.plan.statistics.edges_reused = s->reused() - reused;
        const Outcome issued = issue(r.plan, s, options, "", res.plan);
        if (!issued.ok())
          res.plan = asm_msgs::AssemblyPlan();
        return issued;
      });
}

bool PlannerNode::onRepair(asm_msgs::RepairStep::Request& req, asm_msgs::RepairStep::Response& res)
{
  return serve(
      "repair", res,
      [&]() -> Outcome
      {
        if (req.plan_id.empty())
          return Outcome::failure(StatusCode::UNKNOWN_PLAN,
                                  "repair needs the plan_id of the plan that failed");
        Outcome error;
        const IssuedPlan* issued = findPlan(req.plan_id, error);
        if (!issued)
          return error;
        const int steps = static_cast<int>(issued->plan.steps.size());
        if (req.step < 0 || req.step >= steps)
          return invalid("step " + std::to_string(req.step) + " is out of range: plan " +
                         req.plan_id + " has steps 0.." + std::to_string(steps - 1));
        const asm_msgs::FailureReport& f = req.failure;
        // The executive's behaviour names (the crane's too: a step's BraceStructure or
        // RepositionStructure can fail and be repaired like its drives).
        if (!oneOf(f.behaviour, {"", "Goto", "Align", "Manipulate", "Brace", "Reposition",
                                 "ReturnComponent", "ReleaseBrace"}))
          return invalid(
              "failure.behaviour must be \"\", Goto, Align, Manipulate, Brace, "
              "Reposition, ReturnComponent or ReleaseBrace, not '" +
              f.behaviour + "'");
        const std::shared_ptr<GoalSession> s = issued->session;
        FailureReport report;
        report.step = req.step;
        report.subtask = f.subtask;
        report.behaviour = f.behaviour;
        report.failure = f.failure;
        report.has_robot_pose = f.robot_pose_known;
        report.carrying = f.carrying;
        report.progress = f.progress;
        std::string why;
        if (f.robot_pose_known && !fromPoseMsg(f.robot_pose, report.robot_pose, why))
          return invalid("failure.robot_pose: " + why);
        if (!fromObstacleMsgs(f.obstacles, s->observedObstacles().size(), report.obstacles, why))
          return invalid("failure.obstacles: " + why);
        const std::string parent = req.plan_id;
        const SearchOptions options = issued->options;
        RecoveryPlanner recovery(*s->graph, s->costs(), s->optimistic(), options);
        const RepairResult r = recovery.repair(issued->plan, report);
        if (r.outcome.code != StatusCode::INVALID_REQUEST && !s->motion)
          s->observed.insert(s->observed.end(), report.obstacles.begin(), report.obstacles.end());
        if (!r.outcome.ok())
          return r.outcome;
        res.plan.statistics.edges_evaluated = r.stats.edges_evaluated;
        res.plan.statistics.edges_reused = r.stats.edges_reused;
        res.plan.statistics.iterations = 1;
        res.plan.statistics.planning_time = r.stats.seconds;
        const Outcome out = issue(r.plan, s, options, parent, res.plan);
        if (!out.ok())
        {
          res.plan = asm_msgs::AssemblyPlan();
          return out;
        }
        return Outcome::success(r.outcome.message + " -> " + out.message);
      });
}

bool PlannerNode::onReplan(asm_msgs::Replan::Request& req, asm_msgs::Replan::Response& res)
{
  return serve(
      "replan", res,
      [&]() -> Outcome
      {
        const Outcome limit = checkTimeLimit(req.time_limit);
        if (!limit.ok())
          return limit;
        Outcome error;
        const std::shared_ptr<GoalSession> s = findSession(req.plan_id, error);
        if (!s)
          return error;
        const IssuedPlan* parent = findPlan(req.plan_id, error);
        const AssemblyModel& model = *s->model;
        ReplanRequest r;
        std::string why;
        if (!idsToIndices(req.installed, model, "installed", r.installed, why) ||
            !idToIndex(req.carried, model, "carried", r.carried, why) ||
            !idToIndex(req.braced, model, "braced", r.braced, why) ||
            !fromImpassableMsgs(req.impassable, model, r.impassable, why))
          return invalid(why);
        r.has_robot_pose = req.robot_pose_known;
        if (req.robot_pose_known && !fromPoseMsg(req.robot_pose, r.robot_pose, why))
          return invalid("robot_pose: " + why);
        if (!fromObstacleMsgs(req.obstacles, s->observedObstacles().size(), r.obstacles, why))
          return invalid("obstacles: " + why);
        SearchOptions options = parent ? parent->options : searchOptions(s->goal, "", "");
        options.time_limit = req.time_limit;
        if (!options.anytime)
          options.escalate_after = replan_escalate_after_;
        RecoveryPlanner recovery(*s->graph, s->costs(), s->optimistic(), options);
        const uint64_t computed = s->computed(), reused = s->reused();
        const ReplanResult result = recovery.replan(r);
        if (result.outcome.code != StatusCode::INVALID_REQUEST && !s->motion)
          s->observed.insert(s->observed.end(), r.obstacles.begin(), r.obstacles.end());
        if (!result.outcome.ok())
          return result.outcome;
        res.plan.statistics = toStatisticsMsg(result.search);
        res.plan.statistics.edges_evaluated =
            s->motion ? s->computed() - computed : result.search.edges_evaluated;
        res.plan.statistics.edges_reused = s->reused() - reused;
        res.plan.statistics.planning_time = result.stats.seconds;
        const std::string parent_name = parent ? (req.plan_id.empty() ? latest_ : req.plan_id) : "";
        const Outcome out = issue(result.plan, s, options, parent_name, res.plan);
        if (!out.ok())
        {
          res.plan = asm_msgs::AssemblyPlan();
          return out;
        }
        return Outcome::success(result.outcome.message + " -> " + out.message);
      });
}

bool PlannerNode::onGraphStats(asm_msgs::GetGraphStats::Request& req,
                               asm_msgs::GetGraphStats::Response& res)
{
  return serve("graph_stats", res,
               [&]() -> Outcome
               {
                 Outcome error;
                 const std::shared_ptr<GoalSession> s = findSession(req.plan_id, error);
                 if (!s)
                   return error;
                 res.goal_name = s->goal.name;
                 res.cost_model = s->cost_model;
                 for (int i = 0; i < s->model->size(); ++i)
                   res.components.push_back(toComponentMsg(*s->model, i));
                 res.edges_evaluated = s->computed();
                 res.edges_reused = s->reused();
                 res.cache_size = s->motion ? s->motion->cacheSize() : 0;
                 for (const std::string& id : order_)
                   if (plans_.at(id).session == s)
                     res.plan_ids.push_back(id);
                 if (!req.count)
                   return Outcome::success("goal '" + s->goal.name + "': " +
                                           std::to_string(s->model->size()) + " components");
                 if (!s->counted)
                 {
                   s->count_outcome =
                       countGraph(*s->graph, s->counts, static_cast<uint64_t>(count_max_states_));
                   s->counted = true;
                 }
                 if (!s->count_outcome.ok())
                   return s->count_outcome;
                 res.counts = toCountsMsg(s->counts);
                 return Outcome::success("goal '" + s->goal.name +
                                         "': " + std::to_string(s->counts.vertices) +
                                         " vertices, " + std::to_string(s->counts.edges) +
                                         " edges, " + formatCount(s->counts.traces) + " traces");
               });
}

}  // namespace node
}  // namespace asm_planner

int main(int argc, char** argv)
{
  ros::init(argc, argv, "planner_node");
  ros::NodeHandle nh, pnh("~");
  asm_planner::node::PlannerNode node(nh, pnh);
  if (!node.init())
    return 1;
  ros::spin();
  return 0;
}
