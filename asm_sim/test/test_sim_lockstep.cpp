/// @file test_sim_lockstep.cpp
/// The simulator's lockstep gate: which grant lets it step on, and when.
#include <gtest/gtest.h>

#include "asm_sim/lockstep.h"

using namespace asm_sim;

namespace
{
LockstepGrant grant(uint32_t seq, uint64_t session, uint32_t goals, uint32_t cancels)
{
  LockstepGrant g;
  g.seq = seq;
  g.session = session;
  g.until = 1.0;
  g.run_until = 2.0;
  g.goals_sent = goals;
  g.cancels_sent = cancels;
  return g;
}
}  // namespace

TEST(LockstepGate, OnlyAGrantOfTheCurrentStopCounts)
{
  LockstepGate gate;
  EXPECT_FALSE(gate.offer(grant(1, 7, 0, 0), 0, 0)) << "no stop yet";
  const uint32_t first = gate.stop();
  EXPECT_TRUE(gate.waiting());
  EXPECT_FALSE(gate.granted());
  EXPECT_FALSE(gate.offer(grant(first + 1, 7, 0, 0), 0, 0)) << "a grant of another stop";
  EXPECT_FALSE(gate.granted());
  EXPECT_TRUE(gate.offer(grant(first, 7, 0, 0), 0, 0));
  EXPECT_TRUE(gate.granted());
  EXPECT_TRUE(gate.arrived(0, 0));
  const LockstepGrant g = gate.take();
  EXPECT_FALSE(gate.waiting());
  EXPECT_EQ(LockstepGate::target(g, false), 1.0);
  EXPECT_EQ(LockstepGate::target(g, true), 2.0);
  EXPECT_FALSE(gate.offer(grant(first, 7, 0, 0), 0, 0)) << "a grant used already";
  EXPECT_EQ(gate.stop(), first + 1);
}

TEST(LockstepGate, WaitsForTheGoalsAndCancelsTheGrantCounts)
{
  LockstepGate gate;
  // The session's first grant: what arrived before counts as everything it sent.
  ASSERT_TRUE(gate.offer(grant(gate.stop(), 7, 0, 0), 4, 1));
  EXPECT_TRUE(gate.arrived(4, 1));
  gate.take();
  // The executive sent a goal and a cancel in its tick; the grant overtook them.
  ASSERT_TRUE(gate.offer(grant(gate.stop(), 7, 1, 1), 4, 1));
  EXPECT_FALSE(gate.arrived(4, 1));
  EXPECT_FALSE(gate.arrived(5, 1)) << "the cancel is still on its way";
  EXPECT_TRUE(gate.arrived(5, 2));
  gate.take();
  EXPECT_FALSE(gate.arrived(5, 2)) << "no grant held";
}

TEST(LockstepGate, ANewSessionSetsANewBaseline)
{
  LockstepGate gate;
  ASSERT_TRUE(gate.offer(grant(gate.stop(), 7, 0, 0), 0, 0));
  gate.take();
  ASSERT_TRUE(gate.offer(grant(gate.stop(), 7, 3, 0), 3, 0));
  EXPECT_TRUE(gate.arrived(3, 0));
  gate.take();
  // The executive restarted: its totals begin at 0 again, the simulator's do not.
  ASSERT_TRUE(gate.offer(grant(gate.stop(), 8, 0, 0), 3, 0));
  EXPECT_TRUE(gate.arrived(3, 0));
  gate.take();
  ASSERT_TRUE(gate.offer(grant(gate.stop(), 8, 1, 0), 3, 0));
  EXPECT_FALSE(gate.arrived(3, 0)) << "its first goal has not arrived";
  EXPECT_TRUE(gate.arrived(4, 0));
}

TEST(LockstepGate, ResetForgetsTheStop)
{
  LockstepGate gate;
  const uint32_t s = gate.stop();
  gate.reset();
  EXPECT_FALSE(gate.waiting());
  EXPECT_FALSE(gate.offer(grant(s, 7, 0, 0), 0, 0));
  EXPECT_EQ(gate.stop(), s + 1) << "a fresh stop, with a new number";
}
