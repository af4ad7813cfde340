/// @file ros_behaviours.cpp
/// Action-client behaviours.
#include "ros_behaviours.h"

#include <algorithm>
#include <functional>

#include <ros/ros.h>

#include "ros_conversions.h"

namespace asm_executive
{
double RosClock::now() const
{
  return ros::Time::now().toSec();
}

namespace
{
/// One action run: waits (without blocking) for the server, sends the goal, maps the result.
template <class ActionT>
class ActionBehaviour : public Behaviour
{
 public:
  using Client = actionlib::SimpleActionClient<ActionT>;
  using Goal = typename ActionT::_action_goal_type::_goal_type;
  using Feedback = typename ActionT::_action_feedback_type::_feedback_type;
  using GoalBuilder = std::function<Goal(const BehaviourParams&)>;

  ActionBehaviour(Client& client, std::string name, GoalBuilder build, double server_timeout,
                  ActionCounts& counts)
      : client_(client),
        name_(std::move(name)),
        build_(std::move(build)),
        server_timeout_(server_timeout),
        counts_(counts)
  {
  }

  void start(const BehaviourParams& params) override
  {
    goal_ = build_(params);
    sent_ = false;
    done_ = false;
    live_ = std::make_shared<Live>();
    started_ = ros::WallTime::now();
    trySend();
  }

  BehaviourResult poll() override
  {
    if (done_)
      return final_;
    if (!sent_ && !trySend())
    {
      // Wall time: connecting to a server is not simulated, and simulated time may run many
      // times faster than the wall clock.
      if ((ros::WallTime::now() - started_).toSec() > server_timeout_)
        return finish(BehaviourResult::failed(FailureType::UNAVAILABLE,
                                              "action server " + name_ + " not available after " +
                                                  std::to_string(server_timeout_) + " s (wall)"));
      return withPose(BehaviourResult::running(0.0));
    }
    const actionlib::SimpleClientGoalState state = client_.getState();
    using S = actionlib::SimpleClientGoalState;
    switch (state.state_)
    {
      case S::PENDING:
      case S::ACTIVE:
        return withPose(BehaviourResult::running(live_->progress));
      case S::SUCCEEDED:
      case S::ABORTED:
      case S::PREEMPTED:
      case S::RECALLED:
      {
        const auto result = client_.getResult();
        if (result)
        {
          live_->progress = result->progress;
          live_->pose = fromPose2D(result->final_pose);
          live_->has_pose = true;
        }
        FailureType type = FailureType::PREEMPTED;
        const bool coded = result && failureFromBehaviourCode(result->outcome.code, type);
        if (state.state_ == S::SUCCEEDED && (!result || !coded))
          return finish(withPose(BehaviourResult::succeeded()));
        if (!coded && state.state_ == S::ABORTED)
          type = FailureType::INTERNAL;
        std::string msg =
            result && !result->outcome.message.empty() ? result->outcome.message : state.getText();
        BehaviourResult r = BehaviourResult::failed(type, name_ + ": " + msg, live_->progress);
        if (result && !result->obstacles.empty())
          r.failure.obstacle = fromObstacle(result->obstacles.front());
        return finish(withPose(r));
      }
      case S::REJECTED:
        return finish(withPose(BehaviourResult::failed(
            FailureType::UNAVAILABLE, name_ + " rejected the goal: " + state.getText())));
      case S::LOST:
      default:
        return finish(withPose(BehaviourResult::failed(
            FailureType::UNAVAILABLE, name_ + ": goal lost (" + state.toString() + ")")));
    }
  }

  void halt() override
  {
    if (sent_ && !done_)
    {
      const auto s = client_.getState();
      if (!s.isDone())
      {
        client_.cancelGoal();
        ++counts_.cancels_sent;
      }
    }
    done_ = true;
    final_ = BehaviourResult::failed(FailureType::PREEMPTED, name_ + " halted");
  }

 private:
  bool trySend()
  {
    if (!client_.isServerConnected())
      return false;
    client_.sendGoal(goal_, typename Client::SimpleDoneCallback(),
                     typename Client::SimpleActiveCallback(),
                     [live = live_](const boost::shared_ptr<const Feedback>& f)
                     {
                       live->progress = f->progress;
                       live->pose = fromPose2D(f->robot_pose);
                       live->has_pose = true;
                     });
    ++counts_.goals_sent;
    sent_ = true;
    return true;
  }

  BehaviourResult withPose(BehaviourResult r) const
  {
    r.has_robot_pose = live_->has_pose;
    r.robot_pose = live_->pose;
    if (r.status == BehaviourStatus::RUNNING)
      r.progress = live_->progress;
    else if (r.status == BehaviourStatus::SUCCEEDED)
      r.progress = 1.0;
    if (r.status == BehaviourStatus::FAILED)
    {
      r.progress = live_->progress;
      r.failure.progress = live_->progress;
      r.failure.has_robot_pose = live_->has_pose;
      r.failure.robot_pose = live_->pose;
    }
    return r;
  }

  BehaviourResult finish(BehaviourResult r)
  {
    done_ = true;
    final_ = r;
    if (sent_)
      client_.stopTrackingGoal();
    return r;
  }

  Client& client_;
  std::string name_;
  GoalBuilder build_;
  double server_timeout_;
  ActionCounts& counts_;
  Goal goal_;
  bool sent_ = false;
  bool done_ = false;
  BehaviourResult final_;
  ros::WallTime started_;
  /// What the feedback callback updates (shared: the callback may outlive the behaviour).
  struct Live
  {
    double progress = 0.0;
    bool has_pose = false;
    Pose2D pose;
  };
  std::shared_ptr<Live> live_ = std::make_shared<Live>();
};

/// Runs two behaviours one after the other (ReturnComponent: Goto, then Manipulate PLACE).
/// Progress is split evenly between them.
class SequenceBehaviour : public Behaviour
{
 public:
  SequenceBehaviour(std::unique_ptr<Behaviour> first, std::unique_ptr<Behaviour> second)
      : first_(std::move(first)), second_(std::move(second))
  {
  }

  void start(const BehaviourParams& params) override
  {
    params_ = params;
    in_second_ = false;
    first_->start(params);
  }

  BehaviourResult poll() override
  {
    BehaviourResult r = (in_second_ ? second_ : first_)->poll();
    const double base = in_second_ ? 0.5 : 0.0;
    if (r.status == BehaviourStatus::SUCCEEDED && !in_second_)
    {
      in_second_ = true;
      second_->start(params_);
      r = BehaviourResult::running(0.5);
      return r;
    }
    if (r.status != BehaviourStatus::SUCCEEDED)
    {
      r.progress = base + 0.5 * r.progress;
      r.failure.progress = r.progress;
    }
    return r;
  }

  void halt() override { (in_second_ ? second_ : first_)->halt(); }

 private:
  std::unique_ptr<Behaviour> first_, second_;
  BehaviourParams params_;
  bool in_second_ = false;
};

asm_msgs::GotoGoal gotoGoal(const BehaviourParams& p)
{
  asm_msgs::GotoGoal g;
  for (const Pose2D& w : p.waypoints)
    g.waypoints.push_back(toPose2D(w));
  g.carrying = p.carrying || p.kind == BehaviourKind::RETURN_COMPONENT;
  if (g.carrying)
    g.component_id = p.component_id;
  return g;
}

asm_msgs::AlignGoal alignGoal(const BehaviourParams& p)
{
  asm_msgs::AlignGoal g;
  g.markers.assign(p.markers.begin(), p.markers.end());
  g.component_id = p.component_id;
  return g;
}

asm_msgs::ManipulateGoal manipulateGoal(const BehaviourParams& p)
{
  asm_msgs::ManipulateGoal g;
  g.component_id = p.component_id;
  g.component = p.component;
  if (p.kind == BehaviourKind::RETURN_COMPONENT)
    g.operation = asm_msgs::ManipulateGoal::PLACE;
  else
    g.operation = p.mode == ManipulateMode::GRASP ? asm_msgs::ManipulateGoal::GRASP
                                                  : asm_msgs::ManipulateGoal::INSTALL;
  g.slot = toPose2D(p.slot);
  g.install_pose.position.x = p.pose[0];
  g.install_pose.position.y = p.pose[1];
  g.install_pose.position.z = p.pose[2];
  g.install_pose.orientation = toPose(Pose2D{0.0, 0.0, p.pose[3]}).orientation;
  g.connections = p.connections;
  return g;
}

asm_msgs::BraceGoal braceGoal(const BehaviourParams& p)
{
  asm_msgs::BraceGoal g;
  g.component_id = p.crane.component_id.empty() ? p.component_id : p.crane.component_id;
  g.component = p.crane.component >= 0 ? p.crane.component : p.component;
  g.hook = toPose2D(p.crane.hook);
  g.release = p.kind == BehaviourKind::RELEASE_BRACE;
  return g;
}

asm_msgs::RepositionGoal repositionGoal(const BehaviourParams& p)
{
  asm_msgs::RepositionGoal g;
  g.component_id = p.crane.component_id;
  g.dx = p.crane.dx;
  g.dy = p.crane.dy;
  return g;
}
}  // namespace

/// Lockstep: before the clients, a subscriber without a callback's work on each result topic.
/// The first subscriber of a topic sets its transport: with TCP_NODELAY, Nagle's algorithm
/// does not hold back the small result messages lockstep waits for.
struct NoDelayResults
{
  explicit NoDelayResults(const RosBehaviourOptions& o)
  {
    if (!o.lockstep)
      return;
    add<asm_msgs::GotoActionResult>(o.goto_action);
    add<asm_msgs::AlignActionResult>(o.align_action);
    add<asm_msgs::ManipulateActionResult>(o.manipulate_action);
    add<asm_msgs::BraceActionResult>(o.brace_action);
    add<asm_msgs::RepositionActionResult>(o.reposition_action);
  }
  template <class ResultT>
  void add(const std::string& action)
  {
    ros::NodeHandle nh;
    subs.push_back(nh.subscribe<ResultT>(action + "/result", 0,
                                         boost::function<void(const typename ResultT::ConstPtr&)>(
                                             [](const typename ResultT::ConstPtr&) {}),
                                         ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }
  std::vector<ros::Subscriber> subs;
};

struct RosBehaviourFactory::Clients
{
  Clients(const RosBehaviourOptions& o, ActionCounts& counts)
      : no_delay(o),
        go(o.goto_action, !o.lockstep),
        align(o.align_action, !o.lockstep),
        manipulate(o.manipulate_action, !o.lockstep),
        brace(o.brace_action, !o.lockstep),
        reposition(o.reposition_action, !o.lockstep)
  {
    if (!o.lockstep)
      return;
    // After the clients' own subscriptions to the same topics, on the same (global) queue: a
    // counted result has been handled by its client.
    ros::NodeHandle nh;
    countResults<asm_msgs::GotoActionResult>(nh, o.goto_action, counts);
    countResults<asm_msgs::AlignActionResult>(nh, o.align_action, counts);
    countResults<asm_msgs::ManipulateActionResult>(nh, o.manipulate_action, counts);
    countResults<asm_msgs::BraceActionResult>(nh, o.brace_action, counts);
    countResults<asm_msgs::RepositionActionResult>(nh, o.reposition_action, counts);
  }

  template <class ResultT>
  void countResults(ros::NodeHandle& nh, const std::string& action, ActionCounts& counts)
  {
    subs.push_back(nh.subscribe<ResultT>(action + "/result", 0,
                                         [&counts](const typename ResultT::ConstPtr&)
                                         { ++counts.results_received; }));
  }

  NoDelayResults no_delay;  ///< first: it sets the result topics' transport
  actionlib::SimpleActionClient<asm_msgs::GotoAction> go;
  actionlib::SimpleActionClient<asm_msgs::AlignAction> align;
  actionlib::SimpleActionClient<asm_msgs::ManipulateAction> manipulate;
  actionlib::SimpleActionClient<asm_msgs::BraceAction> brace;
  actionlib::SimpleActionClient<asm_msgs::RepositionAction> reposition;
  std::vector<ros::Subscriber> subs;
};

RosBehaviourFactory::RosBehaviourFactory(const RosBehaviourOptions& options,
                                         const ComponentMap& components)
    : options_(options),
      components_(components),
      clients_(std::make_unique<Clients>(options, counts_))
{
}

RosBehaviourFactory::~RosBehaviourFactory() = default;

std::unique_ptr<Behaviour> RosBehaviourFactory::create(BehaviourKind kind)
{
  const double t = options_.server_timeout;
  Clients& c = *clients_;
  ActionCounts& n = counts_;
  switch (kind)
  {
    case BehaviourKind::GOTO:
      return std::make_unique<ActionBehaviour<asm_msgs::GotoAction>>(c.go, options_.goto_action,
                                                                     gotoGoal, t, n);
    case BehaviourKind::ALIGN:
      return std::make_unique<ActionBehaviour<asm_msgs::AlignAction>>(
          c.align, options_.align_action, alignGoal, t, n);
    case BehaviourKind::MANIPULATE:
      return std::make_unique<ActionBehaviour<asm_msgs::ManipulateAction>>(
          c.manipulate, options_.manipulate_action, manipulateGoal, t, n);
    case BehaviourKind::BRACE:
    case BehaviourKind::RELEASE_BRACE:
      return std::make_unique<ActionBehaviour<asm_msgs::BraceAction>>(
          c.brace, options_.brace_action, braceGoal, t, n);
    case BehaviourKind::REPOSITION:
      return std::make_unique<ActionBehaviour<asm_msgs::RepositionAction>>(
          c.reposition, options_.reposition_action, repositionGoal, t, n);
    case BehaviourKind::RETURN_COMPONENT:
      return std::make_unique<SequenceBehaviour>(
          std::make_unique<ActionBehaviour<asm_msgs::GotoAction>>(c.go, options_.goto_action,
                                                                  gotoGoal, t, n),
          std::make_unique<ActionBehaviour<asm_msgs::ManipulateAction>>(
              c.manipulate, options_.manipulate_action, manipulateGoal, t, n));
  }
  return nullptr;
}

void RosBehaviourFactory::cancelAll()
{
  // One cancel message per client.
  clients_->go.cancelAllGoals();
  clients_->align.cancelAllGoals();
  clients_->manipulate.cancelAllGoals();
  clients_->brace.cancelAllGoals();
  clients_->reposition.cancelAllGoals();
  counts_.cancels_sent += 5;
}

}  // namespace asm_executive
