/// @file lockstep.cpp
#include "asm_executive/lockstep.h"

namespace asm_executive
{
void LockstepTurn::onStatus(uint32_t seq, double stamp, uint32_t results, bool stepped_freely,
                            double wall_now)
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
  results_ = results;
  stepped_freely_ = stepped_freely;
  status_wall_ = wall_now;
}

LockstepTurn::Turn LockstepTurn::turn(double ros_now, double wall_now, uint32_t results_received,
                                      double wait_limit, bool* late)
{
  if (late)
    *late = false;
  if (!pending())
    return Turn::WAIT;
  if (!hello_)
  {
    // The first status: what came before is another executive's (or no one's).
    hello_ = true;
    taken_ = results_received;
    return Turn::HELLO;
  }
  // The results of this stop were published after the previous one was taken, and each one
  // reaches this executive unless the simulator stepped while no one was answering.
  const bool results = stepped_freely_ || results_received - taken_ >= results_;
  if (ros_now >= stamp_ - 1e-9 && results)
  {
    taken_ = results_received;
    return Turn::TICK;
  }
  if (wall_now - status_wall_ < wait_limit)
    return Turn::WAIT;
  if (late)
    *late = true;
  taken_ = results_received;
  return Turn::TICK;
}

}  // namespace asm_executive
