/// @file lattice_goal.h
/// Test helper: the generated goal of a W x H lattice with the generator's defaults.
#pragma once

#include <gtest/gtest.h>

#include "asm_planner/lattice.h"

namespace asm_planner
{
namespace test
{
/// `lattice W H` with every other option at its default (a gtest failure when it fails).
inline GoalSpec latticeGoal(int w, int h)
{
  LatticeOptions o;
  o.width = w;
  o.height = h;
  GoalSpec g;
  EXPECT_TRUE(makeLatticeGoal(o, g).ok());
  return g;
}
}  // namespace test
}  // namespace asm_planner
