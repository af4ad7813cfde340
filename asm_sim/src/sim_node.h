/// @file sim_node.h
/// sim_node's parameters and node class (private to the sim_node executable).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <lcm/lcm-cpp.hpp>

#include "asm_planner/goal.h"
#include "asm_sim/fault_io.h"
#include "asm_sim/lockstep.h"
#include "asm_sim/sim_report.h"
#include "sim_ros.h"

namespace asm_sim
{
/// sim_node's parameters (README, "sim_node").
struct SimNodeParams
{
  std::string goal_file;
  int seed = 0;
  double dt = 0.02;
  double real_time_factor = 0.0;       ///< while a behaviour runs; <= 0: as fast as possible
  double idle_real_time_factor = 1.0;  ///< while none runs (> 0, so that clients see time pass)
  std::string lcm_url = DEFAULT_LCM_URL;
  std::string fault_channel = FAULT_CHANNEL;  ///< answers on fault_channel + "_STATUS"
  SimConfig config;                           ///< with the ~config/NAME overrides
  int align_min_visible = 2;                  ///< Align: requested markers that must be seen
  double state_sim_period = 0.0;  ///< > 0: also publish sim/state every this many simulated s
  /// While no behaviour runs and the planner says it is busy (a std_msgs/Bool on
  /// planner_busy_topic, from a live publisher), the clock stands still: planning takes no
  /// simulated time, so faults and timeouts do not depend on how fast the planner was.
  bool pause_while_planning = false;
  std::string planner_busy_topic = "/planner_node/busy";
  /// Lockstep with the executive (README, "Lockstep"): while a grant publisher is connected the
  /// simulator stops after each grant, publishes ~lockstep_status and waits for the next grant.
  bool lockstep = false;
  std::string lockstep_grant_topic = "/executive/lockstep_grant";
  /// Wall s without an answer (and without a busy planner) before the simulator steps on freely
  /// until the next grant: an executive that died or hangs does not stop the clock.
  double lockstep_timeout = 5.0;
};

class SimNode;

/// One action server; the node's loop drives it (no execute thread).
class ServerBase
{
 public:
  virtual ~ServerBase() = default;
  /// True while it has an active goal.
  virtual bool active() const = 0;
  /// Ends the active goal with `state` (SUCCEEDED, PREEMPTED or ABORTED by its code).
  virtual void finish(const BehaviourState& state) = 0;
  /// Publishes the progress and the believed pose of the running behaviour.
  virtual void feedback() = 0;
};

/// The simulator node.
class SimNode
{
 public:
  SimNode(const asm_planner::GoalSpec& goal, const SimNodeParams& params);
  /// Opens LCM, starts the servers; false (logged) when LCM cannot be opened.
  bool start();
  /// Steps until shutdown; returns the exit status.
  int run();

  SimWorld& world() { return world_; }
  /// Before a server starts a behaviour: another server's active goal ends PREEMPTED.
  void releaseOthers(ServerBase* server, BehaviourKind kind);
  /// The server whose goal the world now runs.
  void setCurrent(ServerBase* server) { current_ = server; }
  ServerBase* current() const { return current_; }
  /// A server ended its goal with `state`.
  void goalEnded(ServerBase* server, const BehaviourState& state);
  /// Align is starting: remember the belief (Align moves world -> odom, not odom -> base_link).
  void noteAlignStart() { align_start_belief_ = world_.odomPose(); }
  /// A server published a result (counted for the lockstep status).
  void noteResultSent() { ++results_window_; }

 private:
  template <class ActionT>
  void addServer(
      const std::string& name, BehaviourKind kind, ResultCode reject_code,
      std::function<bool(const typename ActionT::_action_goal_type::_goal_type&, std::string&)>
          start);
  /// ROS callbacks (waiting up to `wait` wall s for the first) and LCM messages.
  void pollIo(double wait = 0.0);
  /// One turn of lockstep: waits for, or steps under, a grant. False when the loop must step
  /// freely instead (no executive connected, or it has not answered for ~lockstep_timeout).
  bool lockstepTurn();
  void publishStop();
  void stepOnce(bool busy);
  /// True when the clock stands still (SimNodeParams::pause_while_planning).
  bool plannerHolds() const;
  void afterStep(double wall_now);
  void publishClock();
  void publishFrames();
  void onFault(const lcm::ReceiveBuffer* buffer, const std::string& channel,
               const asm_lcm::fault_command_t* command);
  void publishFaultStatus(int request_id, bool accepted, const std::string& error, int fault_id);
  bool faultsChanged();

  SimNodeParams params_;
  SimWorld world_;
  ros::NodeHandle nh_, pnh_{"~"};
  ros::Publisher clock_pub_, state_pub_, markers_pub_, faults_pub_;
  ros::Subscriber planner_busy_sub_;
  bool planner_busy_ = false;  ///< the last planner_busy_topic message
  tf2_ros::TransformBroadcaster tf_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::vector<std::unique_ptr<ServerBase>> servers_;
  ServerBase* current_ = nullptr;
  OdomFrames frames_;
  Pose2D align_start_belief_;
  StepPacer pacer_;
  std::vector<int> fault_requests_;  ///< request id per fault id
  std::vector<int> fault_signature_;
  bool ended_ = false;  ///< a goal ended since the last publication
  double last_io_ = -1.0, last_clock_ = -1.0, last_frames_ = -1.0, last_state_ = -1.0,
         last_markers_ = -1.0, last_feedback_ = -1.0;
  double busy_wall_ = 0.0, busy_sim_ = 0.0;
  double last_state_sim_ = 0.0;  ///< simulated time of the last sim/state
  LockstepGate gate_;
  ros::Publisher lockstep_pub_;
  ros::Subscriber grant_sub_;
  std::vector<ros::Subscriber> count_subs_;  ///< goal and cancel messages, counted
  uint32_t goals_received_ = 0, cancels_received_ = 0;
  uint32_t results_window_ = 0;  ///< results published since the last stop
  bool stepped_freely_ = true;   ///< steps since the last stop that no grant allowed
  double wait_since_ = 0.0;      ///< wall time the current stop began, or its grant arrived
  bool lockstep_free_ = false;   ///< stepping freely after ~lockstep_timeout
};

}  // namespace asm_sim
