/// @file ros_behaviours.h
/// The core's behaviours as actionlib clients of the behaviour servers (asm_sim or a real robot):
/// Goto, Align, Manipulate, Brace and Reposition; ReturnComponent is Goto then Manipulate PLACE,
/// ReleaseBrace is Brace with `release`. Nothing blocks: goals are sent from start() and their
/// state is read in poll(), which the node calls from its tick loop.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <actionlib/client/simple_action_client.h>
#include <asm_msgs/AlignAction.h>
#include <asm_msgs/BraceAction.h>
#include <asm_msgs/GotoAction.h>
#include <asm_msgs/ManipulateAction.h>
#include <asm_msgs/RepositionAction.h>

#include "asm_executive/behaviour.h"
#include "asm_executive/clock.h"

namespace asm_executive
{
class ComponentMap;

/// The executive's clock on ROS time (simulated time when /use_sim_time is set).
class RosClock : public Clock
{
 public:
  double now() const override;
};

/// Action names and timing of the behaviour clients.
struct RosBehaviourOptions
{
  std::string goto_action = "sim/goto";
  std::string align_action = "sim/align";
  std::string manipulate_action = "sim/manipulate";
  std::string brace_action = "sim/brace";
  std::string reposition_action = "sim/reposition";
  /// Wall-clock seconds a behaviour waits for its server before it fails UNAVAILABLE.
  double server_timeout = 5.0;
  /// Lockstep with the simulator: the clients run on the node's callback queue (no spin thread),
  /// so a result is in its client once the node's loop has handled it, and the factory counts
  /// goals and cancels sent and results received.
  bool lockstep = false;
};

/// Messages of the behaviour actions, counted for lockstep (totals since the node started).
struct ActionCounts
{
  uint32_t goals_sent = 0;
  uint32_t cancels_sent = 0;
  uint32_t results_received = 0;  ///< every result message on the actions' result topics
};

/// Creates action-client behaviours. The clients are made once (one per action) and shared by
/// the behaviours of their kind; the core runs at most one behaviour of a kind at a time.
class RosBehaviourFactory : public BehaviourFactory
{
 public:
  /// Clients of `options`' actions; `components` names the components in goals (must outlive it).
  RosBehaviourFactory(const RosBehaviourOptions& options, const ComponentMap& components);
  ~RosBehaviourFactory() override;

  std::unique_ptr<Behaviour> create(BehaviourKind kind) override;
  /// Cancels every goal the clients track (shutdown, preemption).
  void cancelAll();
  /// What the clients sent and received (counted with RosBehaviourOptions::lockstep).
  const ActionCounts& counts() const { return counts_; }

 private:
  struct Clients;
  RosBehaviourOptions options_;
  const ComponentMap& components_;
  ActionCounts counts_;  ///< before clients_, which count into it
  std::unique_ptr<Clients> clients_;
};

}  // namespace asm_executive
