// The motion evaluator's evaluations written to a file and read back (plan files that carry
// their search's evaluations to planner_node).
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "asm_planner/assembly_graph.h"
#include "asm_planner/motion_cost.h"
#include "asm_planner/plan.h"
#include "asm_planner/search.h"
#include "motion_test_util.h"

using namespace asm_planner;
using namespace asm_planner::test;

namespace
{
std::string tempPath(const std::string& name)
{
  return "/tmp/asm_motion_cache_" + std::to_string(::getpid()) + "_" + name;
}

PlanResult search(const AssemblyGraph& graph, MotionEdgeEvaluator& motion)
{
  MotionBoundCost bound(motion);
  AssemblyPlanner planner(graph, motion, &bound);
  SearchOptions o;
  o.time_limit = 60.0;
  planner.setup(o);
  return planner.solve();
}

std::string readAll(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(MotionCache, ASavedSearchIsReplayedWithoutEvaluating)
{
  const GoalSpec g = lattice(1, 1);
  const AssemblyModel m(g);
  const AssemblyGraph graph(m);
  MotionEdgeEvaluator first(m);
  const PlanResult made = search(graph, first);
  ASSERT_TRUE(made.outcome.ok()) << made.outcome.message;
  ASSERT_GT(first.cacheSize(), 0u);
  const std::string file = tempPath("good");
  const Outcome saved = first.saveEvaluations(file);
  ASSERT_TRUE(saved.ok()) << saved.message;

  // A fresh evaluator with the file: the same search evaluates nothing and finds the same plan.
  MotionEdgeEvaluator second(m);
  const Outcome loaded = second.loadEvaluations(file);
  ASSERT_TRUE(loaded.ok()) << loaded.message;
  EXPECT_EQ(second.cacheSize(), first.cacheSize());
  EXPECT_EQ(second.driveCacheSize(), first.driveCacheSize());
  const PlanResult again = search(graph, second);
  ASSERT_TRUE(again.outcome.ok()) << again.outcome.message;
  EXPECT_EQ(second.evaluations(), 0u);
  EXPECT_EQ(again.plan.cost, made.plan.cost);  // bit for bit: hexadecimal floats
  ASSERT_EQ(again.plan.steps.size(), made.plan.steps.size());
  for (std::size_t i = 0; i < made.plan.steps.size(); ++i)
  {
    const PlanStep& a = made.plan.steps[i];
    const PlanStep& b = again.plan.steps[i];
    EXPECT_EQ(a.component, b.component) << i;
    EXPECT_EQ(a.approach, b.approach) << i;
    ASSERT_EQ(a.install_path.size(), b.install_path.size()) << i;
    for (std::size_t k = 0; k < a.install_path.size(); ++k)
      EXPECT_EQ(a.install_path[k].yaw, b.install_path[k].yaw) << i;
  }
  // Saved again, the file is the same (nothing lost on the way).
  const std::string copy = tempPath("copy");
  ASSERT_TRUE(second.saveEvaluations(copy).ok());
  EXPECT_EQ(readAll(copy).size(), readAll(file).size());
  std::remove(copy.c_str());
  std::remove(file.c_str());
}

TEST(MotionCache, AFileForOtherOptionsOrCorruptIsRefusedNamingIt)
{
  const GoalSpec g = lattice(1, 1);
  const AssemblyModel m(g);
  MotionEdgeEvaluator motion(m);
  const std::vector<Word> s = state(m, {"n0_0"});
  ASSERT_TRUE(motion.evaluate({s.data(), m.indexOf("bx0_0"), 0, START_POSITION}).feasible);
  const std::string file = tempPath("small");
  ASSERT_TRUE(motion.saveEvaluations(file).ok());

  // Other options (the drive margin), another goal (a moved obstacle): refused, nothing added.
  MotionCostOptions margin = motion.options();
  margin.drive.drive_margin = true;
  MotionEdgeEvaluator other(m, margin);
  Outcome o = other.loadEvaluations(file);
  EXPECT_EQ(o.code, StatusCode::INVALID_REQUEST);
  EXPECT_NE(o.message.find("evaluations file " + file), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("drive_margin 1"), std::string::npos) << o.message;
  EXPECT_EQ(other.cacheSize(), 0u);
  // Evaluations made checking the motions' samples alone are not the sweep-checked ones.
  MotionCostOptions samples_only = motion.options();
  samples_only.drive.sweep_tolerance = 0.0;
  MotionEdgeEvaluator unswept(m, samples_only);
  o = unswept.loadEvaluations(file);
  EXPECT_EQ(o.code, StatusCode::INVALID_REQUEST);
  EXPECT_NE(o.message.find("sweep_tolerance 0.001"), std::string::npos) << o.message;
  EXPECT_EQ(unswept.cacheSize(), 0u);
  GoalSpec moved = g;
  moved.environment.obstacles.push_back(box("crate", 1.0, 1.0, 0.2, 0.2));
  const AssemblyModel mm(moved);
  MotionEdgeEvaluator elsewhere(mm);
  EXPECT_NE(elsewhere.loadEvaluations(file).message.find("another goal"), std::string::npos);

  // Truncated: refused at the line it ends on; not a file at all; a missing file.
  const std::string text = readAll(file);
  const std::string cut = tempPath("cut");
  std::ofstream(cut) << text.substr(0, text.size() / 2);
  MotionEdgeEvaluator fresh(m);
  o = fresh.loadEvaluations(cut);
  EXPECT_EQ(o.code, StatusCode::INVALID_REQUEST);
  EXPECT_NE(o.message.find("line "), std::string::npos) << o.message;
  EXPECT_EQ(fresh.cacheSize(), 0u);
  std::ofstream(cut) << "goal: not this\n";
  EXPECT_NE(fresh.loadEvaluations(cut).message.find("not an evaluations file"), std::string::npos);
  EXPECT_NE(fresh.loadEvaluations(tempPath("missing")).message.find("cannot be read"),
            std::string::npos);

  // An evaluator that knows an observed obstacle neither writes nor reads one.
  fresh.addObstacle(box("seen", 1.0, 1.0, 0.2, 0.2));
  EXPECT_EQ(fresh.saveEvaluations(cut).code, StatusCode::INVALID_REQUEST);
  EXPECT_EQ(fresh.loadEvaluations(file).code, StatusCode::INVALID_REQUEST);
  std::remove(cut.c_str());
  std::remove(file.c_str());
}

TEST(MotionCache, APlanFileNamesItsEvaluations)
{
  const GoalSpec g = lattice(1, 1);
  const AssemblyModel m(g);
  const AssemblyGraph graph(m);
  MotionEdgeEvaluator motion(m);
  PlanResult made = search(graph, motion);
  ASSERT_TRUE(made.outcome.ok()) << made.outcome.message;
  made.plan.evaluations = "plan.evaluations";
  const std::string file = tempPath("plan.yaml");
  std::ofstream(file) << planToYaml(made.plan, m);
  Plan read;
  const Outcome o = readPlanYaml(file, m, read);
  ASSERT_TRUE(o.ok()) << o.message;
  EXPECT_EQ(read.evaluations, "plan.evaluations");
  made.plan.evaluations.clear();
  std::ofstream(file) << planToYaml(made.plan, m);
  ASSERT_TRUE(readPlanYaml(file, m, read).ok());
  EXPECT_TRUE(read.evaluations.empty());
  std::remove(file.c_str());
}
