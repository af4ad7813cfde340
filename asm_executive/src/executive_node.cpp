/// @file executive_node.cpp
/// executive_node: the thin ROS shell over asm_executive_core. It serves the `~assemble` action
/// (asm_msgs/AssembleStructure): plans through planner_node, instantiates the task tree and ticks
/// it at `~rate` Hz on ROS time. Behaviours are action clients of the behaviour servers, the
/// planner is a service client, the operator is a topic pair. It publishes `~task_tree` at every
/// change (and at 2 Hz) and saves progress to `~progress_file` after every step.
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include <actionlib/server/simple_action_server.h>
#include <asm_msgs/AssembleStructureAction.h>
#include <asm_msgs/LockstepGrant.h>
#include <asm_msgs/LockstepStatus.h>
#include <asm_msgs/SimState.h>
#include <asm_msgs/TaskTree.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "asm_executive/executive.h"
#include "asm_executive/lockstep.h"
#include "ros_behaviours.h"
#include "ros_config.h"
#include "ros_conversions.h"
#include "ros_operator.h"
#include "ros_planner.h"

namespace asm_executive
{
namespace
{
using AssembleServer = actionlib::SimpleActionServer<asm_msgs::AssembleStructureAction>;
using Result = asm_msgs::AssembleStructureResult;

const char* resultCodeName(uint8_t code)
{
  switch (code)
  {
    case Result::SUCCESS:
      return "SUCCESS";
    case Result::FAILED:
      return "FAILED";
    case Result::ABORTED:
      return "ABORTED";
    case Result::PREEMPTED:
      return "PREEMPTED";
    case Result::PLANNER_UNAVAILABLE:
      return "PLANNER_UNAVAILABLE";
    case Result::NO_PLAN:
      return "NO_PLAN";
  }
  return "UNKNOWN";
}

bool fileExists(const std::string& path)
{
  std::ifstream f(path);
  return f.good();
}
}  // namespace

/// The node: one assembly at a time.
class ExecutiveNode
{
 public:
  /// Reads the parameters of `pnh`; init() must succeed before spin().
  ExecutiveNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {}

  /// Reads the parameters and creates the clients and the action server; false with `error`.
  bool init(std::string& error)
  {
    ExecutiveConfig config;
    if (!loadConfig(pnh_, config, error))
      return false;
    RosBehaviourOptions bo;
    pnh_.param("actions/goto", bo.goto_action, bo.goto_action);
    pnh_.param("actions/align", bo.align_action, bo.align_action);
    pnh_.param("actions/manipulate", bo.manipulate_action, bo.manipulate_action);
    pnh_.param("actions/brace", bo.brace_action, bo.brace_action);
    pnh_.param("actions/reposition", bo.reposition_action, bo.reposition_action);
    pnh_.param("behaviour_server_timeout", bo.server_timeout, bo.server_timeout);
    pnh_.param("lockstep", lockstep_, false);
    pnh_.param("lockstep_slice", lockstep_slice_, 1.0);
    pnh_.param("lockstep_wait", lockstep_wait_, 5.0);
    std::string status_topic;
    pnh_.param<std::string>("lockstep_status_topic", status_topic, "/sim/lockstep_status");
    bo.lockstep = lockstep_;
    RosPlannerOptions po;
    pnh_.param("services/plan", po.plan_service, po.plan_service);
    pnh_.param("services/repair", po.repair_service, po.repair_service);
    pnh_.param("services/replan", po.replan_service, po.replan_service);
    pnh_.param("services/graph_stats", po.stats_service, po.stats_service);
    pnh_.param("planner_timeout", po.timeout, po.timeout);
    pnh_.param("plan_time_limit", po.time_limit, po.time_limit);
    pnh_.param("progress_file", progress_file_, std::string());
    pnh_.param("gripper_state_topic", gripper_topic_, std::string("/sim/state"));
    pnh_.param("resume_wait", resume_wait_, 30.0);
    pnh_.param("rate", rate_, 50.0);
    bool use_operator = true;
    pnh_.param("operator", use_operator, true);
    if (po.timeout <= 0.0 || po.time_limit <= 0.0 || rate_ <= 0.0 || bo.server_timeout <= 0.0)
    {
      error = "~planner_timeout, ~plan_time_limit, ~rate and ~behaviour_server_timeout must be > 0";
      return false;
    }
    if (lockstep_ && !(lockstep_slice_ > 0.0 && lockstep_wait_ > 0.0))
    {
      error = "~lockstep_slice and ~lockstep_wait must be > 0 (s)";
      return false;
    }

    behaviours_ = std::make_unique<RosBehaviourFactory>(bo, components_);
    planner_ = std::make_unique<RosPlanner>(po, components_);
    if (use_operator)
      operator_ = std::make_unique<RosOperator>(pnh_, components_);
    executive_ =
        std::make_unique<Executive>(config, *behaviours_, *planner_, operator_.get(), clock_);
    executive_->setJournal([this]() { saveProgressNow(); });
    // The gripper's state (and whether the robot is busy), read only when resuming with a
    // gripper operation in flight; its own queue, so that waiting for it runs nothing else.
    ros::SubscribeOptions so = ros::SubscribeOptions::create<asm_msgs::SimState>(
        gripper_topic_, 1,
        [this](const asm_msgs::SimState::ConstPtr& m)
        {
          gripper_seen_ = true;
          gripper_held_ = m->carried;
          robot_busy_ = m->behaviour_status == "RUNNING";
        },
        ros::VoidPtr(), &gripper_queue_);
    gripper_sub_ = nh_.subscribe(so);
    ROS_INFO_STREAM("executive: configuration\n"
                    << config.describe() << "operator console: " << (use_operator ? "on" : "off"));
    tree_pub_ = pnh_.advertise<asm_msgs::TaskTree>("task_tree", 5, true);
    server_ = std::make_unique<AssembleServer>(pnh_, "assemble", false);
    server_->registerGoalCallback([this]() { onGoal(); });
    server_->registerPreemptCallback([this]() { onPreempt(); });
    server_->start();
    // Last: the simulator stops for this executive once it sees the grant publisher.
    if (lockstep_)
    {
      session_ = static_cast<uint64_t>(ros::WallTime::now().toNSec());
      grant_pub_ = pnh_.advertise<asm_msgs::LockstepGrant>("lockstep_grant", 10);
      status_sub_ = nh_.subscribe<asm_msgs::LockstepStatus>(
          status_topic, 10,
          boost::function<void(const asm_msgs::LockstepStatus::ConstPtr&)>(
              [this](const asm_msgs::LockstepStatus::ConstPtr& m) {
                turn_.onStatus(m->seq, m->stamp.toSec(), m->results, m->stepped_freely,
                               ros::WallTime::now().toSec());
              }),
          ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    }
    return true;
  }

  /// Ticks until shutdown.
  void spin()
  {
    if (lockstep_)
      spinLockstep();
    else
    {
      ros::Rate rate(rate_);
      while (ros::ok())
      {
        ros::spinOnce();
        tickAll();
        rate.sleep();
      }
    }
    if (active_)
    {
      executive_->halt();
      saveProgressNow();
    }
  }

 private:
  void tickAll()
  {
    if (has_pending_)
    {
      has_pending_ = false;
      startGoal(pending_goal_);
    }
    if (active_)
      tickOnce();
    publishTree(false);
  }

  /// Ticks once per simulator stop and answers it with a grant (asm_sim/README.md, "Lockstep").
  /// With no simulator in lockstep (no status publisher, or none for ~lockstep_wait), it ticks
  /// at ~rate on ROS time.
  void spinLockstep()
  {
    const double period = 1.0 / rate_;
    ros::Time next_tick;
    ros::WallTime last_grant;
    while (ros::ok())
    {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(1e-3));
      const double wall = ros::WallTime::now().toSec();
      const bool engaged =
          status_sub_.getNumPublishers() > 0 && turn_.engaged(wall, lockstep_wait_);
      if (!engaged)
      {
        const ros::Time now = ros::Time::now();
        if (now >= next_tick)
        {
          tickAll();
          next_tick = now + ros::Duration(period);
        }
        continue;
      }
      bool late = false;
      const ActionCounts& counts = behaviours_->counts();
      const LockstepTurn::Turn t = turn_.turn(ros::Time::now().toSec(), wall,
                                              counts.results_received, lockstep_wait_, &late);
      if (t == LockstepTurn::Turn::WAIT)
        continue;

      if (late)
        ROS_WARN(
            "executive: lockstep: the clock or the results of stop %u did not arrive in "
            "%.1f s (wall): ticking anyway",
            turn_.seq(), lockstep_wait_);
      if (t == LockstepTurn::Turn::TICK)
      {
        // Nothing to assemble: let simulated time pass at about the wall clock's pace.
        if (!active_ && !has_pending_)
          ros::WallTime::sleepUntil(last_grant + ros::WallDuration(period));
        tickAll();
      }
      asm_msgs::LockstepGrant g;
      g.seq = turn_.seq();
      g.session = session_;
      g.until = ros::Time(turn_.stamp() + period);
      g.run_until = ros::Time(turn_.stamp() + lockstep_slice_);
      g.goals_sent = counts.goals_sent;
      g.cancels_sent = counts.cancels_sent;
      grant_pub_.publish(g);
      last_grant = ros::WallTime::now();
      turn_.answered(last_grant.toSec());
    }
  }

  void onGoal()
  {
    if (active_)
    {
      ROS_WARN("executive: a new goal preempts the running assembly");
      executive_->halt();
      active_ = false;
      saveProgressNow();
    }
    pending_goal_ = *server_->acceptNewGoal();
    has_pending_ = true;
  }

  void onPreempt()
  {
    if (!server_->isActive())
      return;
    has_pending_ = false;
    if (active_)
    {
      executive_->halt();
      active_ = false;
      saveProgressNow();
    }
    const Result r = makeResult(Result::PREEMPTED, "cancelled: the task tree was halted");
    ROS_WARN("executive: %s; safe state: %s", r.message.c_str(), r.safe_state.c_str());
    publishTree(true);
    server_->setPreempted(r, r.message);
  }

  void startGoal(const asm_msgs::AssembleStructureGoal& goal)
  {
    asm_msgs::PlanAssembly::Request req;
    req.goal_file = goal.goal_file;
    req.goal_yaml = goal.goal_yaml;
    req.cost_model = goal.cost_model;
    req.time_limit = goal.time_limit;
    req.plan_file = goal.plan_file;
    PlanData plan;
    std::string message;
    bool unavailable = false;
    const OutcomeCode code = planner_->plan(req, plan, message, unavailable);
    if (!server_->isActive())
      return;  // cancelled while planning
    if (code != OutcomeCode::SUCCESS)
    {
      abort(unavailable ? Result::PLANNER_UNAVAILABLE : Result::NO_PLAN, message);
      return;
    }
    ROS_INFO("executive: %s: %zu steps", planner_->planId().c_str(), plan.steps.size());
    Progress saved;
    std::string error;
    if (!goal.ignore_progress && !progress_file_.empty() && fileExists(progress_file_))
    {
      if (!loadProgress(progress_file_, saved, &error))
      {
        abort(Result::FAILED, "cannot resume from " + progress_file_ + ": " + error);
        return;
      }
      if (saved.in_flight.active() && !reconcileWithGripper(saved, error))
      {
        abort(Result::FAILED, "cannot resume from " + progress_file_ + ": " + error);
        return;
      }
      ROS_INFO("executive: resuming from %s (%zu installed): re-planning", progress_file_.c_str(),
               saved.installed.size());
      const OutcomeCode rc = executive_->resume(saved, &message);
      if (rc != OutcomeCode::SUCCESS)
      {
        abort(planner_->lastUnavailable() ? Result::PLANNER_UNAVAILABLE : Result::NO_PLAN,
              std::string("resume: re-plan failed: ") + outcomeName(rc) + ": " + message);
        return;
      }
    }
    else
    {
      executive_->load(plan);
    }
    active_ = true;
    last_saved_key_.clear();
    saveProgressIfChanged();
    publishTree(true);
  }

  void tickOnce()
  {
    const NodeStatus status = executive_->tick();
    saveProgressIfChanged();
    publishTree(false);
    publishFeedback();
    if (!isTerminal(status))
      return;
    active_ = false;
    saveProgressNow();
    publishTree(true);
    if (status == NodeStatus::SUCCEEDED)
    {
      const Result r = makeResult(
          Result::SUCCESS, "assembled: " + std::to_string(executive_->world().installed.size()) +
                               " components installed");
      ROS_INFO("executive: %s", r.message.c_str());
      if (!progress_file_.empty())
        std::remove(progress_file_.c_str());  // done: nothing to resume
      server_->setSucceeded(r, r.message);
      return;
    }
    const auto& f = executive_->failure();
    uint8_t code = Result::FAILED;
    if (f && f->type == FailureType::ABORTED)
      code = Result::ABORTED;
    else if (f && planner_->lastUnavailable())
      code = Result::PLANNER_UNAVAILABLE;
    else if (status == NodeStatus::HALTED)
      code = Result::PREEMPTED;
    abort(code, f ? f->describe() : std::string("the assembly ended ") + nodeStatusName(status));
  }

  void abort(uint8_t code, const std::string& message)
  {
    active_ = false;
    const Result r = makeResult(code, message);
    ROS_ERROR("executive: %s: %s", r.name.c_str(), message.c_str());
    server_->setAborted(r, r.message);
  }

  std::string safeState() const
  {
    const WorldState& w = executive_->world();
    std::string s = w.isCarrying() ? "carrying " + components_.id(w.carried) : "robot free";
    s += w.isBraced() ? "; crane braces " + components_.id(w.braced) : "; crane free";
    s += "; nothing running";
    return s;
  }

  Result makeResult(uint8_t code, const std::string& message) const
  {
    Result r;
    r.code = code;
    r.name = resultCodeName(code);
    r.message = message;
    const auto& f = executive_->failure();
    if (f && code != Result::SUCCESS)
      r.failure = failureTypeName(f->type);
    r.plan_id = planner_->planId();
    const WorldState& w = executive_->world();
    r.installed = components_.ids(std::vector<int>(w.installed.begin(), w.installed.end()));
    r.safe_state = safeState();
    r.recoveries = toRecoveryCounts(w.recoveries);
    return r;
  }

  void publishFeedback()
  {
    const AssembleStructure* tree = executive_->tree();
    if (!tree || !server_->isActive())
      return;
    asm_msgs::AssembleStructureFeedback fb;
    const std::vector<StepParams> steps = tree->planSteps();
    fb.current_step = tree->nextStep();
    fb.total_steps = static_cast<int>(steps.size());
    if (fb.current_step < fb.total_steps)
      fb.current_component = steps[static_cast<std::size_t>(fb.current_step)].component_id;
    const std::vector<NodeSnapshot>& nodes = last_nodes_;
    for (const NodeSnapshot& n : nodes)
      if (n.status == NodeStatus::RUNNING)
        fb.active_behaviour = n.name;
    fb.summary = std::to_string(countStatus(nodes, NodeStatus::SUCCEEDED)) + " succeeded, " +
                 std::to_string(countStatus(nodes, NodeStatus::RUNNING)) + " running, " +
                 std::to_string(countStatus(nodes, NodeStatus::FAILED)) + " failed, " +
                 std::to_string(countStatus(nodes, NodeStatus::PENDING)) + " pending";
    fb.installed_count = static_cast<int>(executive_->world().installed.size());
    fb.recoveries = toRecoveryCounts(executive_->world().recoveries);
    server_->publishFeedback(fb);
  }

  /// Publishes the tree when it changed, or every 0.5 s, or when `force`.
  void publishTree(bool force)
  {
    const ros::Time now = ros::Time::now();
    const bool due = force || (now - last_tree_pub_).toSec() >= 0.5;
    // The snapshot of a large tree takes milliseconds; ticks in lockstep wait for it. A retry
    // can leave every status as it was: the counters and the world are in the signature too.
    std::vector<uint8_t> signature = executive_->signature();
    const WorldState& w = executive_->world();
    const RecoveryCounters& rc = w.recoveries;
    for (int v : {rc.contingency, rc.repair, rc.repair_succeeded, rc.replan, rc.replan_succeeded,
                  rc.operator_requests, static_cast<int>(w.installed.size()), w.carried, w.braced,
                  static_cast<int>(executive_->tree() ? executive_->tree()->generation() : 0)})
      for (int b = 0; b < 4; ++b)
        signature.push_back(static_cast<uint8_t>((v >> (8 * b)) & 0xff));
    if (!due && signature == last_signature_)
      return;
    last_signature_ = std::move(signature);
    last_nodes_ = executive_->snapshot();
    const std::string text = snapshotToText(last_nodes_);
    if (!due && text == last_tree_text_)
      return;
    asm_msgs::TaskTree t = toTaskTree(last_nodes_, executive_->world(), components_);
    t.header.stamp = now;
    t.plan_id = planner_->planId();
    tree_pub_.publish(t);
    last_tree_text_ = text;
    last_tree_pub_ = now;
  }

  /// Waits (up to ~resume_wait s) until the robot is idle and reconciles `saved` with what
  /// the gripper holds; false with `error` when no state arrives or the gripper contradicts it.
  bool reconcileWithGripper(Progress& saved, std::string& error)
  {
    const std::string what = std::string(inFlightOpName(saved.in_flight.op)) + " of " +
                             components_.id(saved.in_flight.component);
    ROS_INFO("executive: %s was in flight when the executive stopped: reading the gripper on %s",
             what.c_str(), gripper_topic_.c_str());
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(resume_wait_);
    gripper_seen_ = false;
    while (ros::ok() && (!gripper_seen_ || robot_busy_) && ros::WallTime::now() < until)
      gripper_queue_.callAvailable(ros::WallDuration(0.05));
    if (!gripper_seen_ || robot_busy_)
    {
      error = what + " was in flight, and " +
              (gripper_seen_ ? "the robot was still busy"
                             : "no gripper state arrived on " + gripper_topic_) +
              " after " + std::to_string(resume_wait_) + " s";
      return false;
    }
    const int held = components_.index(gripper_held_);
    if (!gripper_held_.empty() && held < 0)
    {
      error = what + " was in flight, and the gripper holds \"" + gripper_held_ +
              "\", which is no component of the plan";
      return false;
    }
    std::string message;
    if (!reconcileInFlight(saved, held, message))
    {
      error = message;
      return false;
    }
    ROS_INFO("executive: %s", message.c_str());
    return true;
  }

  void saveProgressIfChanged()
  {
    if (progress_file_.empty() || !executive_->tree())
      return;
    const Progress p = executive_->progress();
    std::string key = std::to_string(p.next_step) + "/" + std::to_string(p.steps.size()) + "/" +
                      std::to_string(p.carried) + "/" + std::to_string(p.braced) + "/" +
                      std::to_string(executive_->tree()->generation()) + "/" +
                      inFlightOpName(p.in_flight.op) + std::to_string(p.in_flight.component);
    for (int i : p.installed)
      key += "," + std::to_string(i);
    if (key == last_saved_key_)
      return;
    last_saved_key_ = key;
    std::string error;
    if (!saveProgress(progress_file_, p, &error))
      ROS_ERROR("executive: cannot save progress: %s", error.c_str());
  }

  void saveProgressNow()
  {
    last_saved_key_.clear();
    saveProgressIfChanged();
  }

  ros::NodeHandle nh_, pnh_;
  ComponentMap components_;
  RosClock clock_;
  std::unique_ptr<RosBehaviourFactory> behaviours_;
  std::unique_ptr<RosPlanner> planner_;
  std::unique_ptr<RosOperator> operator_;
  std::unique_ptr<Executive> executive_;
  std::unique_ptr<AssembleServer> server_;
  ros::Publisher tree_pub_;
  std::string progress_file_;
  std::string gripper_topic_;
  double resume_wait_ = 30.0;
  ros::CallbackQueue gripper_queue_;
  ros::Subscriber gripper_sub_;
  bool gripper_seen_ = false;
  bool robot_busy_ = true;
  std::string gripper_held_;
  double rate_ = 50.0;
  bool lockstep_ = false;
  double lockstep_slice_ = 1.0, lockstep_wait_ = 5.0;
  uint64_t session_ = 0;
  LockstepTurn turn_;
  ros::Publisher grant_pub_;
  ros::Subscriber status_sub_;
  bool active_ = false;
  bool has_pending_ = false;
  asm_msgs::AssembleStructureGoal pending_goal_;
  std::vector<NodeSnapshot> last_nodes_;
  std::string last_tree_text_;
  std::vector<uint8_t> last_signature_;
  ros::Time last_tree_pub_;
  std::string last_saved_key_;
};

}  // namespace asm_executive

int main(int argc, char** argv)
{
  ros::init(argc, argv, "executive");
  asm_executive::ExecutiveNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  std::string error;
  if (!node.init(error))
  {
    ROS_FATAL("executive: %s", error.c_str());
    return 1;
  }
  node.spin();
  return 0;
}
