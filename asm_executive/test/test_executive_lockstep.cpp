/// @file test_executive_lockstep.cpp
/// The executive's lockstep turn: it ticks once per simulator stop, and only when its clock
/// has reached the stop and every result the simulator published since the previous stop has
/// arrived.
#include <gtest/gtest.h>

#include "asm_executive/lockstep.h"

using namespace asm_executive;
using Turn = LockstepTurn::Turn;

namespace
{
/// A turn that has answered its first status, stop `seq` at `stamp` (the HELLO).
LockstepTurn helloAnswered(uint32_t seq, double stamp)
{
  LockstepTurn t;
  t.onStatus(seq, stamp, 0, false, 0.0);
  EXPECT_EQ(t.turn(stamp, 0.0, 0, 5.0), Turn::HELLO);
  t.answered(0.0);
  return t;
}
}  // namespace

TEST(LockstepTurn, NothingToAnswerBeforeAStatus)
{
  LockstepTurn t;
  EXPECT_FALSE(t.hasStatus());
  EXPECT_EQ(t.turn(0.0, 0.0, 0, 5.0), Turn::WAIT);
}

TEST(LockstepTurn, TheFirstStatusIsAnsweredWithoutATick)
{
  LockstepTurn t;
  // Two results went to another executive before this one counted any: never waited for.
  t.onStatus(3, 10.0, 2, false, 100.0);
  EXPECT_TRUE(t.pending());
  EXPECT_EQ(t.turn(0.0, 100.0, 0, 5.0), Turn::HELLO) << "even with the clock behind";
  t.answered(100.0);
  EXPECT_FALSE(t.pending());
  EXPECT_EQ(t.turn(10.0, 100.0, 0, 5.0), Turn::WAIT) << "answered already";
  t.onStatus(4, 10.02, 0, false, 100.1);
  EXPECT_EQ(t.turn(10.02, 100.1, 0, 5.0), Turn::TICK);
}

TEST(LockstepTurn, WaitsForTheClockAndTheResultsOfTheStop)
{
  LockstepTurn t;
  t.onStatus(1, 1.0, 0, true, 0.0);
  ASSERT_EQ(t.turn(1.0, 0.0, 4, 5.0), Turn::HELLO);  // 4 results of before: not this one's
  t.answered(0.0);
  // The stop after a behaviour ended: one result published since the previous stop.
  t.onStatus(2, 7.5, 1, false, 1.0);
  EXPECT_EQ(t.turn(7.4, 1.0, 5, 5.0), Turn::WAIT) << "/clock is behind the stop";
  EXPECT_EQ(t.turn(7.5, 1.0, 4, 5.0), Turn::WAIT) << "the result is on its way";
  EXPECT_EQ(t.turn(7.5, 1.0, 5, 5.0), Turn::TICK);
  t.answered(1.0);
  EXPECT_EQ(t.seq(), 2u);
  EXPECT_DOUBLE_EQ(t.stamp(), 7.5);
  // Counted from the stop taken: the next stop's result is a new one.
  t.onStatus(3, 8.5, 1, false, 2.0);
  EXPECT_EQ(t.turn(8.5, 2.0, 5, 5.0), Turn::WAIT);
  EXPECT_EQ(t.turn(8.5, 2.0, 6, 5.0), Turn::TICK);
}

TEST(LockstepTurn, AfterFreeSteppingItDoesNotWaitForResultsItMayHaveMissed)
{
  // The executive restarted: the latched status it answered first was the old executive's
  // stop; the simulator stepped on freely meanwhile and its next stop counts results that
  // went to no one.
  LockstepTurn t;
  t.onStatus(220, 200.0, 0, false, 0.0);
  ASSERT_EQ(t.turn(200.0, 0.0, 0, 5.0), Turn::HELLO);
  t.answered(0.0);
  t.onStatus(221, 208.0, 3, true, 0.5);
  EXPECT_EQ(t.turn(208.0, 0.5, 0, 5.0), Turn::TICK);
  t.answered(0.5);
  t.onStatus(222, 209.0, 1, false, 0.6);
  EXPECT_EQ(t.turn(209.0, 0.6, 0, 5.0), Turn::WAIT) << "granted steps: their result counts";
  EXPECT_EQ(t.turn(209.0, 0.6, 1, 5.0), Turn::TICK);
}

TEST(LockstepTurn, TicksLateRatherThanHang)
{
  LockstepTurn t = helloAnswered(1, 1.0);
  t.onStatus(2, 2.0, 1, false, 10.0);
  bool late = true;
  EXPECT_EQ(t.turn(2.0, 14.9, 0, 5.0, &late), Turn::WAIT);
  EXPECT_FALSE(late);
  EXPECT_EQ(t.turn(2.0, 15.1, 0, 5.0, &late), Turn::TICK) << "the result never came";
  EXPECT_TRUE(late);
}

TEST(LockstepTurn, OlderOrRepeatedStatusesAreIgnored)
{
  LockstepTurn t = helloAnswered(5, 5.0);
  t.onStatus(5, 5.0, 0, false, 1.0);
  EXPECT_FALSE(t.pending()) << "the same stop again (a latched status on reconnect)";
  t.onStatus(4, 4.0, 0, false, 1.0);
  EXPECT_FALSE(t.pending()) << "an older stop";
  EXPECT_EQ(t.seq(), 5u);
  t.onStatus(6, 6.0, 0, false, 2.0);
  EXPECT_TRUE(t.pending());
}

TEST(LockstepTurn, EngagedFromTheAnswerNotFromTheStatus)
{
  LockstepTurn t;
  EXPECT_FALSE(t.engaged(0.0, 5.0)) << "no status yet";
  t.onStatus(1, 1.0, 0, false, 0.0);
  EXPECT_TRUE(t.engaged(100.0, 5.0)) << "a status waits for its answer, however long";
  t.turn(1.0, 0.0, 0, 5.0);
  // The tick on it waited 135 s for the planner; the next stop comes after the answer.
  t.answered(135.0);
  EXPECT_TRUE(t.engaged(135.1, 5.0));
  EXPECT_FALSE(t.engaged(140.1, 5.0)) << "no next stop 5 s after the answer: the simulator is gone";
}
