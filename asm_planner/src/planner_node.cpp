// rosrun asm_planner planner_node [_goal_file:=GOAL.yaml] [_cost_model:=proxy|motion] ...
// The planner's ROS shell: services plan, repair, replan, graph_stats; latched markers; static
// frames world -> structure and world -> storage. Every planning decision is asm_planner_core's.
#include <algorithm>
#include <cmath>

#include "asm_planner/goal_parser.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/plan_validator.h"
#include "planner_node.h"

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
  pnh_.param("fixed_clearance", overrides_.fixed_clearance, 0.0);
  pnh_.param("replan_lattice_time_limit", replan_lattice_time_limit_, 0.0);
  pnh_.param("replan_lattice_anywhere", overrides_.replan_lattice_anywhere, false);
  pnh_.param("weight", weight_, 1.0);
  pnh_.param("anytime", anytime_, false);
  pnh_.param("threads", threads_, 1);
  pnh_.param("replan_escalate_after", replan_escalate_after_, 0.0);
  pnh_.param("replan_dead_ends", replan_dead_ends_, true);
  pnh_.param("replan_base_fallback_after", replan_base_fallback_after_, 0.0);
  if (!(overrides_.fixed_clearance >= 0.0 && overrides_.fixed_clearance <= 0.5))
  {
    ROS_FATAL("~fixed_clearance must be a number of metres between 0 and 0.5 (got %g)",
              overrides_.fixed_clearance);
    return false;
  }
  auto lattice_param = [&](const char* name, uint64_t& out)
  {
    int states = 0;
    pnh_.param(name, states, static_cast<int>(out));
    if (states < 0 || static_cast<uint64_t>(states) > MAX_LATTICE_STATES)
    {
      ROS_FATAL("~%s must be a number of lattice states between 0 and %llu (got %d)", name,
                static_cast<unsigned long long>(MAX_LATTICE_STATES), states);
      return false;
    }
    out = static_cast<uint64_t>(states);
    return true;
  };
  if (!lattice_param("lattice_states", overrides_.lattice_states) ||
      !lattice_param("replan_lattice_states", overrides_.replan_lattice_states) ||
      !lattice_param("return_lattice_states", overrides_.return_lattice_states))
    return false;
  if (overrides_.replan_lattice_anywhere && overrides_.replan_lattice_states == 0)
  {
    ROS_FATAL("~replan_lattice_anywhere needs ~replan_lattice_states > 0 (the lattice's states)");
    return false;
  }
  if (!(replan_lattice_time_limit_ >= 0.0 && replan_lattice_time_limit_ <= max_time_limit_))
  {
    ROS_FATAL(
        "~replan_lattice_time_limit must be a number of seconds between 0 and "
        "~max_time_limit %g (got %g)",
        max_time_limit_, replan_lattice_time_limit_);
    return false;
  }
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
  if (!(replan_base_fallback_after_ >= 0.0 && replan_base_fallback_after_ < 1.0))
  {
    ROS_FATAL("~replan_base_fallback_after must be a number in [0, 1) (got %g)",
              replan_base_fallback_after_);
    return false;
  }
  auto evaluations_param = [&](const char* name, uint64_t& out)
  {
    int n = 0;
    pnh_.param(name, n, 0);
    if (n < 0)
    {
      ROS_FATAL("~%s must be a whole number of edge evaluations, 0 for none (got %d)", name, n);
      return false;
    }
    out = static_cast<uint64_t>(n);
    return true;
  };
  if (!evaluations_param("replan_max_evaluations", replan_max_evaluations_) ||
      !evaluations_param("replan_lattice_max_evaluations", replan_lattice_max_evaluations_))
    return false;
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
  busy_pub_ = pnh_.advertise<std_msgs::Bool>("busy", 1, true);
  std_msgs::Bool idle;
  idle.data = false;
  busy_pub_.publish(idle);
  services_.push_back(advertiseBusy("plan", &PlannerNode::onPlan));
  services_.push_back(advertiseBusy("repair", &PlannerNode::onRepair));
  services_.push_back(advertiseBusy("replan", &PlannerNode::onReplan));
  services_.push_back(advertiseBusy("graph_stats", &PlannerNode::onGraphStats));
  ROS_INFO("planner_node: ready (services %s/{plan,repair,replan,graph_stats})",
           pnh_.getNamespace().c_str());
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
