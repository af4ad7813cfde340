/// @file lockstep.cpp
#include "asm_executive/lockstep.h"

namespace asm_executive
{
void LockstepTurn::onStatus(uint32_t seq, double stamp, uint32_t results_sent, double wall_now)
{
  if (has_status_ && seq == seq_)
    return;
  // A simulator that restarted counts from 1 again: take any new number, but never go back to
  // a stop that was just left (the latched status of a reconnect).
  if (has_status_ && seq < seq_ && seq_ - seq < 1000)
    return;
  has_status_ = true;
  seq_ = seq;
  stamp_ = stamp;
  results_sent_ = results_sent;
  status_wall_ = wall_now;
}

LockstepTurn::Turn LockstepTurn::turn(double ros_now, double wall_now, uint32_t results_received,
                                      double wait_limit, bool* late)
{
  if (late)
    *late = false;
  if (!pending())
    return Turn::WAIT;
  if (!has_base_)
  {
    // Results sent before this executive counted (another session's, or before it subscribed)
    // are never waited for.
    has_base_ = true;
    base_ = static_cast<int64_t>(results_sent_) - results_received;
    return Turn::HELLO;
  }
  const bool clock = ros_now >= stamp_ - 1e-9;
  if (clock && static_cast<int64_t>(results_received) + base_ >= results_sent_)
    return Turn::TICK;
  if (wall_now - status_wall_ < wait_limit)
    return Turn::WAIT;
  if (late)
    *late = true;
  return Turn::TICK;
}

}  // namespace asm_executive
