/// @file lockstep.cpp
#include "asm_sim/lockstep.h"

namespace asm_sim
{
uint32_t LockstepGate::stop()
{
  ++seq_;
  waiting_ = true;
  granted_ = false;
  return seq_;
}

bool LockstepGate::offer(const LockstepGrant& grant, uint32_t goals_received,
                         uint32_t cancels_received)
{
  if (!waiting_ || grant.seq != seq_)
    return false;
  if (!has_session_ || grant.session != session_)
  {
    // The executive answers its first status without ticking, so nothing of its own is in flight.
    has_session_ = true;
    session_ = grant.session;
    goals_base_ = static_cast<int64_t>(goals_received) - grant.goals_sent;
    cancels_base_ = static_cast<int64_t>(cancels_received) - grant.cancels_sent;
  }
  grant_ = grant;
  granted_ = true;
  return true;
}

bool LockstepGate::arrived(uint32_t goals_received, uint32_t cancels_received) const
{
  return granted_ && static_cast<int64_t>(goals_received) - goals_base_ >= grant_.goals_sent &&
         static_cast<int64_t>(cancels_received) - cancels_base_ >= grant_.cancels_sent;
}

LockstepGrant LockstepGate::take()
{
  waiting_ = false;
  granted_ = false;
  return grant_;
}

}  // namespace asm_sim
