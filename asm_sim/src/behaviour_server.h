/// @file behaviour_server.h
/// sim_node's action servers: one template over the behaviour actions, driven by the node's
/// loop (no execute thread). Private to the sim_node executable.
#pragma once

#include <functional>
#include <string>

#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>

#include "sim_node.h"
#include "sim_ros.h"

namespace asm_sim
{
template <class ActionT>
class BehaviourServer : public ServerBase
{
 public:
  using Goal = typename ActionT::_action_goal_type::_goal_type;
  using Result = typename ActionT::_action_result_type::_result_type;
  using Feedback = typename ActionT::_action_feedback_type::_feedback_type;
  using Starter = std::function<bool(const Goal&, std::string&)>;

  BehaviourServer(ros::NodeHandle& nh, const std::string& name, SimNode& node, BehaviourKind kind,
                  ResultCode reject_code, Starter start)
      : server_(nh, name, false),
        node_(node),
        kind_(kind),
        reject_code_(reject_code),
        start_(std::move(start))
  {
    server_.registerGoalCallback([this]() { onGoal(); });
    server_.registerPreemptCallback([this]() { onPreempt(); });
    server_.start();
  }

  bool active() const override { return server_.isActive(); }

  void finish(const BehaviourState& state) override
  {
    if (!server_.isActive())
      return;
    const SimWorld& w = node_.world();
    Result r;
    r.outcome = outcomeMsg(state);
    r.final_pose = finalPose(w, kind_);
    r.progress = state.progress;
    r.obstacles = observedObstacles(w, state);
    const std::string text = r.outcome.name + ": " + state.message;
    if (state.code == ResultCode::SUCCESS)
      server_.setSucceeded(r, text);
    else if (state.code == ResultCode::PREEMPTED && server_.isPreemptRequested())
      server_.setPreempted(r, text);
    else
      server_.setAborted(r, text);
    node_.noteResultSent();
    node_.goalEnded(this, state);
  }

  void feedback() override
  {
    if (!server_.isActive())
      return;
    Feedback f;
    f.progress = node_.world().behaviour().progress;
    f.robot_pose = toMsg(node_.world().odomPose());
    server_.publishFeedback(f);
  }

 private:
  void onGoal()
  {
    if (server_.isActive())  // a new goal replaces ours: preempted
      finish(preemptedState("replaced by a new goal"));
    const auto goal = server_.acceptNewGoal();
    std::string error;
    if (!goal || !start_(*goal, error))
    {
      BehaviourState s;
      s.kind = kind_;
      s.status = BehaviourStatus::FAILED;
      s.code = reject_code_;
      s.message = goal ? error : "no goal";
      ROS_WARN("sim: %s goal rejected: %s", behaviourName(kind_), s.message.c_str());
      finish(s);
      return;
    }
    node_.setCurrent(this);
    if (node_.world().behaviour().done())  // failed at the start (bad request, ESTOP)
      finish(node_.world().behaviour());
  }

  void onPreempt()
  {
    if (!server_.isActive() || server_.isNewGoalAvailable())
      return;  // a new goal: onGoal() handles it
    finish(preemptedState("cancelled"));
  }

  BehaviourState preemptedState(const std::string& why)
  {
    SimWorld& w = node_.world();
    if (node_.current() == this && w.behaviour().running())
      w.preempt();
    BehaviourState s = node_.current() == this ? w.behaviour() : BehaviourState();
    s.kind = kind_;
    s.status = BehaviourStatus::FAILED;
    s.code = ResultCode::PREEMPTED;
    s.message = why;
    return s;
  }

  mutable actionlib::SimpleActionServer<ActionT> server_;  // isActive() is not const
  SimNode& node_;
  BehaviourKind kind_;
  ResultCode reject_code_;
  Starter start_;
};

}  // namespace asm_sim
