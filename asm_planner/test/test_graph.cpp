// Graph rules and counts: the paper's single square exactly, our rule's figures for the
// others (equal to the README table), on-demand generation against brute force.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unordered_set>

#include "asm_planner/goal_parser.h"
#include "asm_planner/graph_counter.h"
#include "asm_planner/lattice.h"
#include "scenario_goal.h"

using namespace asm_planner;

namespace
{
GoalSpec lattice(int w, int h, int approaches = 2)
{
  LatticeOptions o;
  o.width = w;
  o.height = h;
  GoalSpec g;
  EXPECT_TRUE(makeLatticeGoal(o, g).ok());
  g.manipulator.approach_positions = approaches;
  return g;
}

std::vector<Word> stateOf(const AssemblyGraph& g, const std::vector<std::string>& ids)
{
  std::vector<Word> s(g.words(), 0);
  for (const std::string& id : ids)
  {
    const int c = g.model().indexOf(id);
    EXPECT_GE(c, 0) << id;
    if (c >= 0)
      setBit(s.data(), c);
  }
  return s;
}

/// Independent walk of the extended graph, goal-to-start: (state, last component, approach).
void countExtendedExplicitly(const AssemblyGraph& g, uint64_t& vertices, uint64_t& edges)
{
  const int k = g.model().approachCount();
  const int n = g.components();
  StateTable states(n);
  std::vector<Word> s(g.words()), t(g.words());
  g.goalState(s.data());
  std::set<std::pair<uint32_t, int>> seen;
  std::vector<std::pair<uint32_t, int>> todo;
  std::vector<int> rem;
  g.removable(s.data(), rem);
  const uint32_t goal_id = states.intern(s.data());
  for (int c : rem)
    for (int a = 0; a < k; ++a)
      if (seen.insert({goal_id, c * k + a}).second)
        todo.push_back({goal_id, c * k + a});
  edges = 0;
  while (!todo.empty())
  {
    const auto [sid, pos] = todo.back();
    todo.pop_back();
    std::copy(states.state(sid), states.state(sid) + g.words(), s.begin());
    clearBit(s.data(), pos / k);
    const uint32_t pid = states.intern(s.data());
    if (popcount(s.data(), g.words()) == 0)
    {
      ++edges;
      seen.insert({pid, -1});
      continue;
    }
    g.removable(s.data(), rem);
    for (int c : rem)
      for (int a = 0; a < k; ++a)
      {
        ++edges;
        if (seen.insert({pid, c * k + a}).second)
          todo.push_back({pid, c * k + a});
      }
  }
  vertices = seen.size();
}

/// The README's figures table: row label -> column header -> cell.
std::map<std::string, std::map<std::string, std::string>> readmeTable()
{
  std::ifstream f(std::string(ASM_PLANNER_SCENARIOS) + "/../README.md");
  std::string line;
  std::vector<std::string> header;
  std::map<std::string, std::map<std::string, std::string>> rows;
  auto cells = [](const std::string& l)
  {
    std::vector<std::string> out;
    std::stringstream ss(l);
    std::string c;
    std::getline(ss, c, '|');
    while (std::getline(ss, c, '|'))
    {
      const auto b = c.find_first_not_of(' ');
      const auto e = c.find_last_not_of(' ');
      out.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
    }
    return out;
  };
  while (std::getline(f, line))
  {
    if (line.rfind("| scenario |", 0) == 0)
      header = cells(line);
    else if (!header.empty() && line.rfind("| `", 0) == 0)
    {
      const auto c = cells(line);
      for (std::size_t i = 1; i < c.size() && i < header.size(); ++i)
        rows[c[0]][header[i]] = c[i];
    }
    else if (!header.empty() && line.rfind("|", 0) != 0)
      header.clear();
  }
  return rows;
}
}  // namespace

TEST(Graph, SingleSquareMatchesPaperExactly)
{
  AssemblyModel m(lattice(1, 1));
  AssemblyGraph g(m);
  GraphCounts c;
  ASSERT_TRUE(countGraph(g, c).ok());
  EXPECT_EQ(c.components, 8);
  EXPECT_EQ(c.vertices, 58u);
  EXPECT_EQ(c.edges, 112u);
  EXPECT_EQ(static_cast<uint64_t>(c.traces), 512u);
  // 1.3e5 candidate sequences of the paper = 512 x 2^8.
  EXPECT_EQ(static_cast<uint64_t>(c.ext_traces), 131072u);
}

TEST(Graph, SingleSquareIsTheSameUnderEveryRule)
{
  AssemblyModel m(lattice(1, 1));
  for (InternalRule rule :
       {InternalRule::UNREACHABLE, InternalRule::SHARED_BEAM_CLOSED_CELL, InternalRule::NONE})
  {
    GraphCounts c;
    ASSERT_TRUE(countGraph(AssemblyGraph(m, rule), c).ok());
    EXPECT_EQ(c.vertices, 58u);
    EXPECT_EQ(c.edges, 112u);
  }
}

TEST(Graph, ClosedCellRuleGivesThePapersTwoSquares)
{
  GraphCounts c;
  AssemblyModel two(lattice(2, 1));
  ASSERT_TRUE(countGraph(AssemblyGraph(two, InternalRule::SHARED_BEAM_CLOSED_CELL), c).ok());
  EXPECT_EQ(c.vertices, 408u);
  EXPECT_EQ(c.edges, 1189u);
  EXPECT_EQ(static_cast<uint64_t>(c.traces), 1218560u);
  AssemblyModel four(lattice(2, 2));
  ASSERT_TRUE(countGraph(AssemblyGraph(four, InternalRule::SHARED_BEAM_CLOSED_CELL), c).ok());
  EXPECT_EQ(c.components, 21);
  EXPECT_EQ(c.vertices, 10525u);
  EXPECT_EQ(c.edges, 51730u);
  EXPECT_EQ(static_cast<uint64_t>(c.traces), 14130207686144ull);
}

TEST(Graph, UnreachableRuleFigures)
{
  GraphCounts c;
  AssemblyModel two(lattice(2, 1));
  ASSERT_TRUE(countGraph(AssemblyGraph(two), c).ok());
  EXPECT_EQ(c.vertices, 456u);
  EXPECT_EQ(c.edges, 1331u);
  EXPECT_EQ(static_cast<uint64_t>(c.traces), 1265664u);
  AssemblyModel four(lattice(2, 2));
  ASSERT_TRUE(countGraph(AssemblyGraph(four), c).ok());
  EXPECT_EQ(c.vertices, 19944u);
  EXPECT_EQ(c.edges, 96881u);
  // Fewer states than with no rule at all: the rule does forbid something.
  GraphCounts none;
  ASSERT_TRUE(countGraph(AssemblyGraph(four, InternalRule::NONE), none).ok());
  EXPECT_LT(c.vertices, none.vertices);
}

TEST(Graph, InnerCellOfA3x3LatticeClosesOnlyUnderTheUnreachableRule)
{
  AssemblyModel m(lattice(3, 3));
  AssemblyGraph reach(m);
  AssemblyGraph closed(m, InternalRule::SHARED_BEAM_CLOSED_CELL);
  // Everything but the inner cell's top beam bx1_2 and one outer beam of the cell above it.
  std::vector<Word> s(reach.words(), 0);
  for (int c = 0; c < m.size(); ++c)
    if (m.component(c).id != "bx1_2" && m.component(c).id != "bx1_3")
      setBit(s.data(), c);
  ASSERT_TRUE(reach.isValid(s.data()));
  const int last = m.indexOf("bx1_2");
  EXPECT_TRUE(reach.canAdd(s.data(), last)) << "reachable from the open cell above";
  EXPECT_FALSE(closed.canAdd(s.data(), last)) << "it would close the inner cell";
  // With the cell above closed too, the beam is enclosed on both sides.
  setBit(s.data(), m.indexOf("bx1_3"));
  EXPECT_FALSE(reach.canAdd(s.data(), last));
}

TEST(Graph, NodeSurroundedByClosedCellsIsInternal)
{
  AssemblyModel m(lattice(2, 2));
  AssemblyGraph g(m);
  std::vector<Word> s(g.words(), 0);
  g.goalState(s.data());
  EXPECT_TRUE(g.isInternal(s.data(), m.indexOf("n1_1")));
  EXPECT_FALSE(g.isInternal(s.data(), m.indexOf("n0_1")));
  EXPECT_FALSE(g.isInternal(s.data(), m.indexOf("bx0_0")));
  EXPECT_TRUE(g.isInternal(s.data(), m.indexOf("bx0_1")));
}

TEST(Graph, ScenarioFiguresEqualReadmeTable)
{
  const auto table = readmeTable();
  ASSERT_EQ(table.size(), 3u) << "README figures table not found or incomplete";
  for (const std::string name : {"single_square", "two_squares", "four_square_lattice"})
  {
    AssemblyModel m(test::scenarioGoal(name + ".yaml"));
    AssemblyGraph g(m);
    GraphCounts c;
    ASSERT_TRUE(countGraph(g, c).ok());
    const std::string key = "`" + name + ".yaml`";
    ASSERT_TRUE(table.count(key)) << key;
    const auto& row = table.at(key);
    EXPECT_EQ(row.at("components"), std::to_string(c.components)) << name;
    EXPECT_EQ(row.at("asm V"), std::to_string(c.vertices)) << name;
    EXPECT_EQ(row.at("asm E"), std::to_string(c.edges)) << name;
    EXPECT_EQ(row.at("asm traces"), formatCount(c.traces)) << name;
    EXPECT_EQ(row.at("asm ext V"), std::to_string(c.ext_vertices)) << name;
    EXPECT_EQ(row.at("asm ext E"), std::to_string(c.ext_edges)) << name;
    EXPECT_EQ(row.at("asm ext traces"), formatCount(c.ext_traces)) << name;
  }
}

TEST(Graph, ExtendedFiguresEqualAnExplicitWalk)
{
  for (auto [w, h, k] : {std::tuple<int, int, int>{1, 1, 2}, {2, 1, 2}, {2, 1, 3}, {1, 1, 1}})
  {
    AssemblyModel m(lattice(w, h, k));
    AssemblyGraph g(m);
    GraphCounts c;
    ASSERT_TRUE(countGraph(g, c).ok());
    uint64_t v = 0, e = 0;
    countExtendedExplicitly(g, v, e);
    EXPECT_EQ(c.ext_vertices, v) << w << "x" << h << " k=" << k;
    EXPECT_EQ(c.ext_edges, e) << w << "x" << h << " k=" << k;
  }
}

TEST(Graph, ValidityRulesHoldUnderEveryRule)
{
  AssemblyModel m(lattice(2, 1));
  AssemblyGraph g(m);
  EXPECT_TRUE(g.isValid(stateOf(g, {}).data()));
  EXPECT_TRUE(g.isValid(stateOf(g, {"bx0_0"}).data())) << "a lone beam is a valid first state";
  EXPECT_TRUE(g.isValid(stateOf(g, {"n0_0", "bx0_0"}).data())) << "a beam may hang from one node";
  EXPECT_FALSE(g.isValid(stateOf(g, {"n0_0", "n1_0"}).data())) << "two nodes with no beam";
  EXPECT_FALSE(g.isValid(stateOf(g, {"bx0_0", "bx1_0"}).data())) << "two lone beams";
  EXPECT_TRUE(g.isValid(stateOf(g, {"bx0_0", "n1_0", "bx1_0"}).data()));
}

TEST(Graph, SharedBeamCannotBeInstalledIntoAClosedCell)
{
  AssemblyModel m(lattice(2, 1));
  AssemblyGraph g(m, InternalRule::SHARED_BEAM_CLOSED_CELL);
  const int middle = m.indexOf("by1_0");
  ASSERT_GE(middle, 0);
  EXPECT_EQ(m.cellsOf(middle).size(), 2u);
  // Left cell's other three beams with their nodes: installing the middle beam would close
  // the left cell around it, so it must come first.
  auto s = stateOf(g, {"n0_0", "n1_0", "n0_1", "n1_1", "bx0_0", "bx0_1", "by0_0"});
  ASSERT_TRUE(g.isValid(s.data()));
  EXPECT_FALSE(g.canAdd(s.data(), middle));
  auto t = stateOf(g, {"n0_0", "n1_0", "bx0_0", "by1_0"});
  EXPECT_TRUE(g.canAdd(t.data(), m.indexOf("n1_1")));
  EXPECT_TRUE(g.canAdd(stateOf(g, {"n1_0"}).data(), middle));
  // Outer beams are never internal.
  EXPECT_EQ(m.cellsOf(m.indexOf("by0_0")).size(), 1u);
}

TEST(Graph, RemovableAgreesWithBruteForce)
{
  AssemblyModel m(lattice(2, 1));
  for (InternalRule rule : {InternalRule::UNREACHABLE, InternalRule::SHARED_BEAM_CLOSED_CELL})
  {
    AssemblyGraph g(m, rule);
    const int n = g.components();
    std::vector<int> fast;
    int checked = 0;
    for (uint32_t bits = 0; bits < (1u << n); ++bits)
    {
      std::vector<Word> s(g.words(), 0);
      s[0] = bits;
      if (!g.isValid(s.data()))
        continue;
      ++checked;
      g.removable(s.data(), fast);
      std::vector<int> slow;
      for (int c = 0; c < n; ++c)
        if (g.canRemove(s.data(), c))
          slow.push_back(c);
      ASSERT_EQ(fast, slow) << "state bits " << bits;
      // canAdd is the reverse of canRemove.
      for (int c = 0; c < n; ++c)
      {
        if (testBit(s.data(), c))
          continue;
        std::vector<Word> t = s;
        setBit(t.data(), c);
        const bool reverse = g.isValid(t.data()) && g.canRemove(t.data(), c);
        ASSERT_EQ(g.canAdd(s.data(), c), reverse && g.stranded(t.data()) < 0)
            << "bits " << bits << " + " << c;
      }
    }
    EXPECT_EQ(checked, 463);  // every connected state, also those not reachable from the goal
  }
}

TEST(Graph, StrandedIsExactlyTheDeadEndsOfTwoSquares)
{
  // Brute force: a valid state can be completed when some edge of the disassembly relation
  // (c removable from s + c) leads to a state that can be completed.
  AssemblyModel m(lattice(2, 1));
  for (InternalRule rule : {InternalRule::UNREACHABLE, InternalRule::SHARED_BEAM_CLOSED_CELL})
  {
    AssemblyGraph g(m, rule);
    const int n = g.components();
    const uint32_t all = (1u << n) - 1;
    std::vector<char> completable(all + 1, 0);
    int dead = 0;
    for (uint32_t bits = all + 1; bits-- > 0;)
    {
      std::vector<Word> s(g.words(), 0);
      s[0] = bits;
      if (!g.isValid(s.data()))
        continue;
      bool ok = bits == all;
      for (int c = 0; c < n && !ok; ++c)
      {
        if (testBit(s.data(), c))
          continue;
        std::vector<Word> t = s;
        setBit(t.data(), c);
        ok = g.isValid(t.data()) && g.canRemove(t.data(), c) && completable[t[0]];
      }
      completable[bits] = ok;
      dead += ok ? 0 : 1;
      ASSERT_EQ(g.stranded(s.data()) < 0, ok) << "bits " << bits;
    }
    EXPECT_GT(dead, 0) << "two squares have dead ends under either rule";
  }
}

TEST(Graph, CellsOfALattice)
{
  AssemblyModel m(lattice(3, 2));
  EXPECT_EQ(m.cells().size(), 6u);
  for (const Cell& c : m.cells())
    EXPECT_EQ(c.beams.size(), 4u);
}

TEST(Graph, CountLimitIsReported)
{
  AssemblyModel m(lattice(2, 2));
  GraphCounts c;
  const Outcome o = countGraph(AssemblyGraph(m), c, 1000);
  EXPECT_EQ(o.code, StatusCode::TIMEOUT);
  EXPECT_NE(o.message.find("1000"), std::string::npos);
}

TEST(Graph, FormatCount)
{
  EXPECT_EQ(formatCount(512), "512");
  EXPECT_EQ(formatCount(1.1e13L), "11000000000000");
  EXPECT_EQ(formatCount(6.5e17L), "6.5e17");
}
