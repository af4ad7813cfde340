/// @file lockstep.h
/// The simulator's side of lockstep with the executive (asm_sim/README.md, "Lockstep"), ROS-free:
/// the simulator stops, publishes a numbered status and steps on only when a grant answers that
/// number and every goal and cancel the grant counts has arrived. So each goal takes effect at
/// the step it was sent for, and a run repeats itself exactly whatever the machine's load.
#pragma once

#include <cstdint>

namespace asm_sim
{
/// One grant (asm_msgs/LockstepGrant without ROS types).
struct LockstepGrant
{
  uint32_t seq = 0;           ///< the stop it answers
  uint64_t session = 0;       ///< the executive's run: its totals restart with it
  double until = 0.0;         ///< no behaviour running: step until this simulated time
  double run_until = 0.0;     ///< a behaviour running: step until it ends or this time
  uint32_t goals_sent = 0;    ///< total goal messages in the session
  uint32_t cancels_sent = 0;  ///< total cancel messages in the session
};

/// Which stop the simulator waits at and whether a grant lets it go on.
class LockstepGate
{
 public:
  /// The simulator stops: returns the number its status must carry. A grant held is dropped.
  uint32_t stop();
  /// Forgets the stop (the executive went away): the next stop() starts afresh.
  void reset() { waiting_ = false, granted_ = false; }
  /// True between stop() and take().
  bool waiting() const { return waiting_; }
  /// The number of the current stop.
  uint32_t seq() const { return seq_; }
  /// A grant arrived, with the totals received so far. False (ignored) when it answers another
  /// stop. A new session's first grant sets the baseline: what has been received counts as
  /// everything it sent.
  bool offer(const LockstepGrant& grant, uint32_t goals_received, uint32_t cancels_received);
  /// True when a grant for the current stop is held.
  bool granted() const { return waiting_ && granted_; }
  /// True when every goal and cancel the held grant counts has been received.
  bool arrived(uint32_t goals_received, uint32_t cancels_received) const;
  /// Uses the held grant: the simulator steps on. Requires granted().
  LockstepGrant take();
  /// Where stepping must stop under `grant`: run_until while a behaviour runs, else until.
  static double target(const LockstepGrant& grant, bool running)
  {
    return running ? grant.run_until : grant.until;
  }

 private:
  uint32_t seq_ = 0;
  bool waiting_ = false, granted_ = false;
  LockstepGrant grant_;
  bool has_session_ = false;
  uint64_t session_ = 0;
  int64_t goals_base_ = 0, cancels_base_ = 0;  ///< received before the session's counting
};

}  // namespace asm_sim
