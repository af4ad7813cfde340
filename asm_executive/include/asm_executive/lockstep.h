/// @file lockstep.h
/// The executive's side of lockstep with the simulator (asm_sim/README.md, "Lockstep"),
/// ROS-free: the simulator stops and publishes a numbered status; the executive ticks once on
/// it, once its clock has reached the stop and every result the simulator sent has arrived,
/// and answers with a grant. Its decisions then happen at the same simulated step in every run.
#pragma once

#include <cstdint>

namespace asm_executive
{
/// Which status to answer and when.
class LockstepTurn
{
 public:
  /// What the node does now.
  enum class Turn
  {
    WAIT,   ///< nothing to answer yet
    HELLO,  ///< the session's first status: answer it without ticking (sets the baseline)
    TICK,   ///< tick, then answer
  };

  /// A status arrived (`wall_now`: wall s): stop `seq` at `stamp`, `results` published since
  /// the previous stop, `stepped_freely` when not every step since was granted. Older or
  /// repeated numbers are ignored.
  void onStatus(uint32_t seq, double stamp, uint32_t results, bool stepped_freely, double wall_now);
  /// What to do, with the ROS clock at `ros_now` and `results_received` results received so far
  /// (a running total). A status that is not ready after `wait_limit` wall s is ticked on
  /// anyway, with `late` set. (/clock and the results come on other connections than the
  /// status, and may come later.) HELLO and TICK take the status: the next one's results are
  /// counted from here.
  Turn turn(double ros_now, double wall_now, uint32_t results_received, double wait_limit,
            bool* late = nullptr);
  /// The newest status is answered, at `wall_now`.
  void answered(double wall_now)
  {
    answered_ = seq_, has_answered_ = true, answered_wall_ = wall_now;
  }
  /// True while the simulator is in lockstep as far as the executive can tell: a status waits
  /// for an answer, or the last one was answered less than `wait_limit` wall s ago (the next
  /// stop is due). Measured from the answer, not from the status: a tick that waited minutes
  /// for the planner must not make the simulator look gone.
  bool engaged(double wall_now, double wait_limit) const
  {
    return has_status_ && (pending() || wall_now - answered_wall_ < wait_limit);
  }
  /// True when a status has arrived that is not answered yet.
  bool pending() const { return has_status_ && (!has_answered_ || seq_ != answered_); }
  bool hasStatus() const { return has_status_; }
  uint32_t seq() const { return seq_; }
  /// Simulated time of the newest status.
  double stamp() const { return stamp_; }

 private:
  bool has_status_ = false, has_answered_ = false, hello_ = false, stepped_freely_ = false;
  uint32_t seq_ = 0, answered_ = 0, results_ = 0;
  double stamp_ = 0.0, status_wall_ = 0.0, answered_wall_ = 0.0;
  uint32_t taken_ = 0;  ///< results received when the previous status was taken
};

}  // namespace asm_executive
