/// @file sim_node.cpp
/// sim_node: the ROS shell over asm_sim_core. It steps the SimWorld itself with the injected
/// time step ~dt, serves the behaviour actions (sim/goto, sim/align, sim/manipulate, sim/brace,
/// sim/reposition), publishes /clock (simulated time), tf, the world state, markers and the
/// faults, and takes faults from LCM (ASM_FAULT). asm_sim/README.md documents the interface.
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <thread>

#include <actionlib/server/simple_action_server.h>
#include <actionlib_msgs/GoalID.h>
#include <asm_msgs/LockstepGrant.h>
#include <asm_msgs/LockstepStatus.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/transform_broadcaster.h>
#include <lcm/lcm-cpp.hpp>

#include "asm_planner/goal_parser.h"
#include "asm_sim/fault_io.h"
#include "asm_sim/sim_report.h"
#include "behaviour_server.h"
#include "sim_node.h"
#include "sim_ros.h"

namespace asm_sim
{
// The outcome codes of sim_report.cpp are those of the message.
static_assert(asm_msgs::BehaviourOutcome::REPOSITION_FAILED == 7 &&
                  asm_msgs::BehaviourOutcome::COLLISION_STOP == 9 &&
                  asm_msgs::BehaviourOutcome::ESTOP == 13,
              "asm_msgs/BehaviourOutcome changed: update asm_sim::outcomeCode");

namespace
{
double wallNow()
{
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

SimNode::SimNode(const asm_planner::GoalSpec& goal, const SimNodeParams& params)
    : params_(params), world_(goal, params.config, static_cast<uint64_t>(params.seed))
{
}

template <class ActionT>
void SimNode::addServer(
    const std::string& name, BehaviourKind kind, ResultCode reject_code,
    std::function<bool(const typename ActionT::_action_goal_type::_goal_type&, std::string&)> start)
{
  // actionlib keeps a finished goal in the status list for status_list_timeout of ROS time (5 s
  // by default). Many times faster than real time that is a few milliseconds of wall time, and
  // a busy client that sees the status list without its goal before the result declares the
  // goal LOST.
  const std::string timeout = name + "/status_list_timeout";
  if (!pnh_.hasParam(timeout))
    pnh_.setParam(timeout, 120.0);
  using ActionGoal = typename ActionT::_action_goal_type;
  if (params_.lockstep)
  {
    // The first subscriber of a topic sets its transport: without TCP_NODELAY, Nagle's
    // algorithm holds back small goal messages for milliseconds, and lockstep waits for each.
    count_subs_.push_back(
        pnh_.subscribe<ActionGoal>(name + "/goal", 0,
                                   boost::function<void(const typename ActionGoal::ConstPtr&)>(
                                       [](const typename ActionGoal::ConstPtr&) {}),
                                   ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    count_subs_.push_back(pnh_.subscribe<actionlib_msgs::GoalID>(
        name + "/cancel", 0,
        boost::function<void(const actionlib_msgs::GoalID::ConstPtr&)>(
            [](const actionlib_msgs::GoalID::ConstPtr&) {}),
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }
  servers_.push_back(
      std::make_unique<BehaviourServer<ActionT>>(pnh_, name, *this, kind, reject_code, start));
  if (!params_.lockstep)
    return;
  // Subscribed after the server, so on the same topic and queue the server's callback runs
  // first: once a message is counted, the server has handled it.
  count_subs_.push_back(pnh_.subscribe<ActionGoal>(
      name + "/goal", 0, [this](const typename ActionGoal::ConstPtr&) { ++goals_received_; }));
  count_subs_.push_back(pnh_.subscribe<actionlib_msgs::GoalID>(
      name + "/cancel", 0,
      [this](const actionlib_msgs::GoalID::ConstPtr&) { ++cancels_received_; }));
}

bool SimNode::start()
{
  if (!params_.lcm_url.empty())
  {
    lcm_ = std::make_unique<lcm::LCM>(params_.lcm_url);
    if (!lcm_->good())
    {
      ROS_FATAL(
          "sim: ~lcm_url: cannot open LCM at '%s' (udpm needs a multicast route, "
          "e.g. ip route add 224.0.0.0/4 dev lo; \"\" disables LCM faults)",
          params_.lcm_url.c_str());
      return false;
    }
    lcm_->subscribe(params_.fault_channel, &SimNode::onFault, this);
  }
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  if (params_.pause_while_planning)
    planner_busy_sub_ = nh_.subscribe<std_msgs::Bool>(params_.planner_busy_topic, 1,
                                                      [this](const std_msgs::Bool::ConstPtr& m)
                                                      { planner_busy_ = m->data; });
  state_pub_ = pnh_.advertise<asm_msgs::SimState>("state", 1, true);
  markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  faults_pub_ = pnh_.advertise<asm_msgs::SimFaultStatus>("faults", 1, true);
  if (params_.lockstep)
  {
    lockstep_pub_ = pnh_.advertise<asm_msgs::LockstepStatus>("lockstep_status", 1, true);
    grant_sub_ = nh_.subscribe<asm_msgs::LockstepGrant>(
        params_.lockstep_grant_topic, 10,
        boost::function<void(const asm_msgs::LockstepGrant::ConstPtr&)>(
            [this](const asm_msgs::LockstepGrant::ConstPtr& m)
            {
              LockstepGrant g;
              g.seq = m->seq;
              g.session = m->session;
              g.until = m->until.toSec();
              g.run_until = m->run_until.toSec();
              g.goals_sent = m->goals_sent;
              g.cancels_sent = m->cancels_sent;
              if (gate_.offer(g, goals_received_, cancels_received_))
                wait_since_ = wallNow();
            }),
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  }

  // A Goto while carrying turns the held component to the approach its last waypoint stands on
  // (ManipulateGoal GRASP names no approach).
  addServer<asm_msgs::GotoAction>(
      "goto", BehaviourKind::GOTO, ResultCode::BLOCKED,
      [this](const asm_msgs::GotoGoal& g, std::string&)
      {
        releaseOthers(nullptr, BehaviourKind::GOTO);
        const GotoRequest r = gotoRequest(g);
        if (world_.carried() >= 0 && !r.waypoints.empty())
        {
          const int k = matchingApproach(world_.model(), world_.carried(), r.waypoints.back());
          if (k >= 0)
            world_.reorientCarried(k);
        }
        if (g.carrying && world_.carried() < 0)
          ROS_WARN("sim: goto says carrying %s, but the gripper is empty", g.component_id.c_str());
        world_.startGoto(r);
        return true;
      });
  addServer<asm_msgs::AlignAction>("align", BehaviourKind::ALIGN, ResultCode::MARKERS_NOT_VISIBLE,
                                   [this](const asm_msgs::AlignGoal& g, std::string&)
                                   {
                                     releaseOthers(nullptr, BehaviourKind::ALIGN);
                                     noteAlignStart();
                                     AlignRequest r = alignRequest(g);
                                     r.min_visible = params_.align_min_visible;
                                     world_.startAlign(r);
                                     return true;
                                   });
  addServer<asm_msgs::ManipulateAction>(
      "manipulate", BehaviourKind::MANIPULATE, ResultCode::GRASP_FAILED,
      [this](const asm_msgs::ManipulateGoal& g, std::string& error)
      {
        ManipulateRequest r;
        if (!manipulateRequest(g, world_, r, error))
          return false;
        releaseOthers(nullptr, BehaviourKind::MANIPULATE);
        world_.startManipulate(r);
        return true;
      });
  addServer<asm_msgs::BraceAction>("brace", BehaviourKind::BRACE, ResultCode::BRACE_FAILED,
                                   [this](const asm_msgs::BraceGoal& g, std::string& error)
                                   {
                                     BraceRequest r;
                                     if (!braceRequest(g, world_, r, error))
                                       return false;
                                     releaseOthers(nullptr, BehaviourKind::BRACE);
                                     world_.startBrace(r);
                                     return true;
                                   });
  addServer<asm_msgs::RepositionAction>("reposition", BehaviourKind::REPOSITION,
                                        ResultCode::BRACE_FAILED,
                                        [this](const asm_msgs::RepositionGoal& g, std::string&)
                                        {
                                          releaseOthers(nullptr, BehaviourKind::REPOSITION);
                                          world_.startReposition(repositionRequest(g));
                                          return true;
                                        });
  ROS_INFO(
      "sim: %d components, seed %d, dt %g s, real-time factor %s, faults on LCM %s %s, "
      "lockstep %s",
      world_.model().size(), params_.seed, params_.dt,
      params_.real_time_factor > 0 ? std::to_string(params_.real_time_factor).c_str()
                                   : "as fast as possible",
      params_.lcm_url.empty() ? "off" : params_.lcm_url.c_str(), params_.fault_channel.c_str(),
      params_.lockstep ? ("with grants on " + params_.lockstep_grant_topic).c_str() : "off");
  return true;
}

void SimNode::releaseOthers(ServerBase* server, BehaviourKind kind)
{
  if (current_ && current_ != server && current_->active())
  {
    if (world_.behaviour().running())
      world_.preempt();
    BehaviourState s = world_.behaviour();
    s.status = BehaviourStatus::FAILED;
    s.code = ResultCode::PREEMPTED;
    s.message = std::string("preempted by ") + behaviourName(kind);
    current_->finish(s);
  }
}

void SimNode::goalEnded(ServerBase* server, const BehaviourState& state)
{
  if (state.kind == BehaviourKind::ALIGN && state.code == ResultCode::SUCCESS && current_ == server)
    frames_.jump(align_start_belief_, world_.odomPose());
  if (current_ == server)
    current_ = nullptr;
  ROS_DEBUG("sim: %s ended %s: %s", behaviourName(state.kind), resultName(state.code),
            state.message.c_str());
  ended_ = true;
}

void SimNode::pollIo(double wait)
{
  ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(wait));
  if (lcm_)
    while (lcm_->handleTimeout(0) > 0)
    {
    }
}

void SimNode::onFault(const lcm::ReceiveBuffer*, const std::string&,
                      const asm_lcm::fault_command_t* command)
{
  FaultCommand c;
  std::string error;
  if (!fromLcm(*command, c, error))
  {
    ROS_WARN("sim: fault command %d rejected: %s", command->request_id, error.c_str());
    publishFaultStatus(command->request_id, false, error, -1);
    return;
  }
  if (c.clear_estop)
  {
    world_.clearEstop();
    ROS_INFO("sim: emergency stop cleared (request %d)", command->request_id);
    publishFaultStatus(command->request_id, true, "", -1);
    return;
  }
  const std::string problem = checkFault(c.fault, &world_.model());
  if (!problem.empty())
  {
    ROS_WARN("sim: fault command %d rejected: %s", command->request_id, problem.c_str());
    publishFaultStatus(command->request_id, false, problem, -1);
    return;
  }
  const int id = world_.injectFault(c.fault);
  fault_requests_.resize(id + 1, -1);
  fault_requests_[id] = command->request_id;
  ROS_INFO("sim: fault %d %s (%s) injected at step %ld", id, faultTypeName(c.fault.type),
           triggerName(c.fault.trigger), world_.stepCount());
  faultsChanged();
  publishFaultStatus(command->request_id, true, "", id);
}

bool SimNode::faultsChanged()
{
  std::vector<int> sig;
  for (const auto& r : world_.faults())
    sig.push_back(r.fired + 2 * r.applied + 4 * r.expired);
  sig.push_back(world_.estopActive());
  if (sig == fault_signature_)
    return false;
  fault_signature_ = sig;
  return true;
}

void SimNode::publishFaultStatus(int request_id, bool accepted, const std::string& error,
                                 int fault_id)
{
  faults_pub_.publish(faultStatusMsg(world_, ros::Time(world_.time())));
  if (!lcm_)
    return;
  asm_lcm::fault_status_t s;
  s.utime = static_cast<int64_t>(world_.time() * 1e6);
  s.step = world_.stepCount();
  s.request_id = request_id;
  s.accepted = accepted;
  s.error = error;
  s.fault_id = fault_id;
  s.estop = world_.estopActive();
  for (const auto& r : world_.faults())
    s.faults.push_back(
        toLcm(r, r.id < static_cast<int>(fault_requests_.size()) ? fault_requests_[r.id] : -1));
  s.num_faults = static_cast<int32_t>(s.faults.size());
  lcm_->publish(params_.fault_channel + "_STATUS", &s);
}

void SimNode::publishClock()
{
  rosgraph_msgs::Clock c;
  c.clock = ros::Time(world_.time());
  clock_pub_.publish(c);
}

void SimNode::publishFrames()
{
  const ros::Time stamp(world_.time());
  const Pose2D& belief = world_.odomPose();
  std::vector<geometry_msgs::TransformStamped> t;
  t.push_back(transformMsg(frames_.worldToOdom(), WORLD_FRAME, ODOM_FRAME, stamp));
  t.push_back(transformMsg(frames_.odomToBase(belief), ODOM_FRAME, BASE_FRAME, stamp));
  t.push_back(transformMsg(world_.truePose(), WORLD_FRAME, TRUE_BASE_FRAME, stamp));
  t.push_back(transformMsg(world_.structurePlacement(), WORLD_FRAME, SIM_STRUCTURE_FRAME, stamp));
  tf_.sendTransform(t);
}

void SimNode::afterStep(double now)
{
  // A goal that ended in this step: publish the time first, then its result.
  if (current_ && world_.behaviour().done())
  {
    publishClock();
    last_clock_ = now;
    current_->finish(world_.behaviour());
  }
  const bool ended = ended_;
  ended_ = false;
  if (ended || now - last_clock_ >= 1e-3)
  {
    publishClock();
    last_clock_ = now;
  }
  if (faultsChanged())
    publishFaultStatus(-1, true, "", -1);
  const ros::Time stamp(world_.time());
  if (ended || now - last_frames_ >= 0.02)
  {
    publishFrames();
    last_frames_ = now;
  }
  if (current_ && now - last_feedback_ >= 0.05)
  {
    current_->feedback();
    last_feedback_ = now;
  }
  const bool sim_due =
      params_.state_sim_period > 0.0 && world_.time() - last_state_sim_ >= params_.state_sim_period;
  if (ended || sim_due || now - last_state_ >= 0.1)
  {
    state_pub_.publish(stateMsg(world_, stamp));
    last_state_ = now;
    last_state_sim_ = world_.time();
  }
  if (ended || now - last_markers_ >= 0.5)
  {
    markers_pub_.publish(worldMarkers(world_, stamp));
    last_markers_ = now;
  }
}

bool SimNode::plannerHolds() const
{
  // A planner that died while busy leaves its last "true" behind: only a live publisher holds.
  return planner_busy_ && planner_busy_sub_ && planner_busy_sub_.getNumPublishers() > 0;
}

void SimNode::stepOnce(bool busy)
{
  const double before = wallNow();
  world_.step(params_.dt);
  if (busy)
  {
    busy_wall_ += wallNow() - before;
    busy_sim_ += params_.dt;
  }
  afterStep(wallNow());
}

void SimNode::publishStop()
{
  // /clock first: the executive ticks only once its clock has reached the stop.
  publishClock();
  last_clock_ = wallNow();
  asm_msgs::LockstepStatus m;
  m.seq = gate_.stop();
  m.stamp = ros::Time(world_.time());
  m.step = static_cast<uint64_t>(world_.stepCount());
  m.behaviour_running = world_.behaviour().running();
  m.goals_received = goals_received_;
  m.cancels_received = cancels_received_;
  m.results = results_window_;
  m.stepped_freely = stepped_freely_;
  results_window_ = 0;
  stepped_freely_ = false;
  lockstep_pub_.publish(m);
  wait_since_ = wallNow();
}

bool SimNode::lockstepTurn()
{
  if (grant_sub_.getNumPublishers() == 0)
  {
    gate_.reset();  // no executive: step freely; the next one gets a fresh stop
    lockstep_free_ = false;
    stepped_freely_ = true;
    return false;
  }
  if (!gate_.waiting())
    publishStop();
  // Blocks until a callback (the grant) arrives, at most 1 ms: no busy wait beside the planner.
  pollIo(1e-3);
  const double now = wallNow();
  const bool ready = gate_.granted() && gate_.arrived(goals_received_, cancels_received_);
  if (!ready)
  {
    if (plannerHolds())
      wait_since_ = now;  // the executive waits for the planner: so does the clock
    if (now - wait_since_ < params_.lockstep_timeout && !lockstep_free_)
    {
      // Stopped, but still seen: a resuming executive reads the gripper from sim/state while
      // it holds the grant back.
      if (now - last_state_ >= 0.1)
      {
        state_pub_.publish(stateMsg(world_, ros::Time(world_.time())));
        last_state_ = now;
      }
      return true;
    }
    if (!lockstep_free_)
      ROS_WARN("sim: lockstep: %s stop %u for %.1f s (wall): stepping freely until the next grant",
               gate_.granted() ? "the goals and cancels of the grant did not arrive at"
                               : "no grant answered",
               gate_.seq(), now - wait_since_);
    lockstep_free_ = true;
    if (!gate_.granted())
    {
      stepped_freely_ = true;
      return false;  // step freely, keep waiting for a grant of this stop
    }
  }
  lockstep_free_ = false;
  const LockstepGrant grant = gate_.take();
  const uint32_t results = results_window_;  // reset only when the next stop is published
  bool busy = world_.behaviour().running();
  do
  {
    // ~real_time_factor paces the steps as it does without lockstep (rviz); idle steps are
    // paced only then: otherwise the executive's grants pace them.
    const double rate = busy                             ? params_.real_time_factor
                        : params_.real_time_factor > 0.0 ? params_.idle_real_time_factor
                                                         : 0.0;
    const double now_wall = wallNow();
    const double at = pacer_.next(now_wall, params_.dt, rate);
    if (at > now_wall)
      std::this_thread::sleep_for(std::chrono::duration<double>(at - now_wall));
    stepOnce(busy);
    busy = world_.behaviour().running();
  } while (results_window_ == results && world_.time() < LockstepGate::target(grant, busy) - 1e-9);
  return true;
}

int SimNode::run()
{
  while (ros::ok())
  {
    if (params_.lockstep && lockstepTurn())
      continue;
    double now = wallNow();
    bool busy = world_.behaviour().running();
    if (!busy || now - last_io_ >= 1e-3)
    {
      pollIo();
      last_io_ = now;
      busy = world_.behaviour().running();
    }
    if (!busy && plannerHolds())
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    const double rate = busy ? params_.real_time_factor : params_.idle_real_time_factor;
    const double at = pacer_.next(now, params_.dt, rate);
    if (at > now)
      std::this_thread::sleep_for(std::chrono::duration<double>(at - now));
    stepOnce(busy);
  }
  ROS_INFO(
      "sim: %ld steps, %.1f s simulated; behaviours ran %.1f simulated s in %.3f s of "
      "stepping (real-time factor %.3g); %u lockstep stops",
      world_.stepCount(), world_.time(), busy_sim_, busy_wall_,
      busy_wall_ > 0 ? busy_sim_ / busy_wall_ : 0.0, gate_.seq());
  return 0;
}

}  // namespace asm_sim

int main(int argc, char** argv)
{
  ros::init(argc, argv, "sim");
  ros::NodeHandle pnh("~");
  asm_sim::SimNodeParams p;
  pnh.param<std::string>("goal_file", p.goal_file, "");
  pnh.param("seed", p.seed, 0);
  pnh.param("dt", p.dt, 0.02);
  pnh.param("real_time_factor", p.real_time_factor, 0.0);
  pnh.param("idle_real_time_factor", p.idle_real_time_factor, 1.0);
  pnh.param<std::string>("lcm_url", p.lcm_url, asm_sim::DEFAULT_LCM_URL);
  pnh.param<std::string>("fault_channel", p.fault_channel, asm_sim::FAULT_CHANNEL);
  pnh.param("align_min_visible", p.align_min_visible, 2);
  pnh.param("state_sim_period", p.state_sim_period, 0.0);
  pnh.param("pause_while_planning", p.pause_while_planning, false);
  pnh.param<std::string>("planner_busy_topic", p.planner_busy_topic, p.planner_busy_topic);
  pnh.param("lockstep", p.lockstep, false);
  pnh.param<std::string>("lockstep_grant_topic", p.lockstep_grant_topic, p.lockstep_grant_topic);
  pnh.param("lockstep_timeout", p.lockstep_timeout, p.lockstep_timeout);
  if (p.lockstep && !(p.lockstep_timeout > 0.0))
  {
    ROS_FATAL("sim: ~lockstep_timeout: %g must be > 0 (wall s)", p.lockstep_timeout);
    return 2;
  }
  if (p.align_min_visible < 1)
  {
    ROS_FATAL("sim: ~align_min_visible: %d must be >= 1", p.align_min_visible);
    return 2;
  }
  if (p.fault_channel.rfind("ASM_", 0) != 0)
  {
    ROS_FATAL("sim: ~fault_channel: '%s' does not start with ASM_", p.fault_channel.c_str());
    return 2;
  }
  if (pnh.hasParam("config"))
  {
    std::map<std::string, double> overrides;
    if (!pnh.getParam("config", overrides))
    {
      ROS_FATAL("sim: ~config: expected a map NAME: number of simulator constants");
      return 2;
    }
    for (const auto& [name, value] : overrides)
    {
      std::string error;
      if (!asm_sim::setConfigValue(p.config, name, value, error))
      {
        ROS_FATAL("sim: ~config/%s", error.c_str());
        return 2;
      }
    }
  }
  if (p.goal_file.empty())
  {
    ROS_FATAL(
        "sim: ~goal_file is not set (a goal YAML, e.g. asm_planner/scenarios/single_square.yaml)");
    return 2;
  }
  if (!(p.dt > 0.0 && p.dt <= 1.0))
  {
    ROS_FATAL("sim: ~dt: %g is not in (0, 1] s", p.dt);
    return 2;
  }
  if (p.seed < 0)
  {
    ROS_FATAL("sim: ~seed: %d is negative", p.seed);
    return 2;
  }
  if (!(p.idle_real_time_factor > 0.0))
  {
    ROS_FATAL("sim: ~idle_real_time_factor: %g must be > 0 (the clock must run while idle)",
              p.idle_real_time_factor);
    return 2;
  }
  if (p.real_time_factor > 0.0 && p.idle_real_time_factor == 1.0)
    p.idle_real_time_factor = p.real_time_factor;
  const asm_planner::GoalParseResult goal = asm_planner::parseGoalFile(p.goal_file);
  if (!goal.errors.empty() || !goal.outcome.ok())
  {
    ROS_FATAL("sim: ~goal_file: %s is not a valid goal:", p.goal_file.c_str());
    for (const auto& e : goal.errors)
      ROS_FATAL("  %s", e.str().c_str());
    if (goal.errors.empty())
      ROS_FATAL("  %s", goal.outcome.message.c_str());
    return 2;
  }
  asm_sim::SimNode node(goal.goal, p);
  if (!node.start())
    return 1;
  return node.run();
}
