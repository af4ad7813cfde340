/// @file test_goal_parser.cpp
/// Goal files: the invalid corpus, the scenarios, the writer round trip and the lattice generator.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "asm_planner/goal_parser.h"
#include "asm_planner/lattice.h"

#ifndef ASM_PLANNER_TEST_DATA
#error "ASM_PLANNER_TEST_DATA must name the test data directory"
#endif
#ifndef ASM_PLANNER_SCENARIOS
#error "ASM_PLANNER_SCENARIOS must name the scenarios directory"
#endif

namespace asm_planner
{
namespace
{
namespace fs = std::filesystem;

const std::string DATA = ASM_PLANNER_TEST_DATA;
const std::string SCENARIOS = ASM_PLANNER_SCENARIOS;

std::string readText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> filesIn(const std::string& dir, const std::string& ext)
{
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ext)
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to)
{
  for (std::size_t k = s.find(from); k != std::string::npos; k = s.find(from, k + to.size()))
    s.replace(k, from.size(), to);
  return s;
}

std::string allErrors(const GoalParseResult& r)
{
  std::string out;
  for (const GoalError& e : r.errors)
    out += "\n  " + e.str();
  return out;
}

/// Every field of two goals equal (source and line numbers aside).
void expectSameGoal(const GoalSpec& a, const GoalSpec& b)
{
  EXPECT_EQ(a.name, b.name);
  const StructureSpec& sa = a.structure;
  const StructureSpec& sb = b.structure;
  EXPECT_EQ(sa.node_size, sb.node_size);
  EXPECT_EQ(sa.beam_section, sb.beam_section);
  ASSERT_EQ(sa.nodes.size(), sb.nodes.size());
  for (std::size_t i = 0; i < sa.nodes.size(); ++i)
  {
    EXPECT_EQ(sa.nodes[i].id, sb.nodes[i].id);
    EXPECT_EQ(sa.nodes[i].position, sb.nodes[i].position) << sa.nodes[i].id;
  }
  ASSERT_EQ(sa.beams.size(), sb.beams.size());
  for (std::size_t i = 0; i < sa.beams.size(); ++i)
  {
    EXPECT_EQ(sa.beams[i].id, sb.beams[i].id);
    EXPECT_EQ(sa.beams[i].nodes, sb.beams[i].nodes);
  }
  EXPECT_EQ(a.placement.x, b.placement.x);
  EXPECT_EQ(a.placement.y, b.placement.y);
  EXPECT_EQ(a.placement.yaw, b.placement.yaw);
  const EnvironmentSpec& ea = a.environment;
  const EnvironmentSpec& eb = b.environment;
  EXPECT_EQ(ea.bounds.min, eb.bounds.min);
  EXPECT_EQ(ea.bounds.max, eb.bounds.max);
  EXPECT_EQ(ea.wall_thickness, eb.wall_thickness);
  EXPECT_EQ(ea.wall_height, eb.wall_height);
  ASSERT_EQ(ea.obstacles.size(), eb.obstacles.size());
  for (std::size_t i = 0; i < ea.obstacles.size(); ++i)
  {
    EXPECT_EQ(ea.obstacles[i].id, eb.obstacles[i].id);
    EXPECT_EQ(ea.obstacles[i].center, eb.obstacles[i].center);
    EXPECT_EQ(ea.obstacles[i].size, eb.obstacles[i].size);
    EXPECT_EQ(ea.obstacles[i].yaw, eb.obstacles[i].yaw);
    EXPECT_EQ(ea.obstacles[i].height, eb.obstacles[i].height);
  }
  EXPECT_EQ(ea.storage.area.min, eb.storage.area.min);
  EXPECT_EQ(ea.storage.area.max, eb.storage.area.max);
  ASSERT_EQ(ea.storage.slots.size(), eb.storage.slots.size());
  for (std::size_t i = 0; i < ea.storage.slots.size(); ++i)
  {
    EXPECT_EQ(ea.storage.slots[i].component, eb.storage.slots[i].component);
    EXPECT_EQ(ea.storage.slots[i].pose.x, eb.storage.slots[i].pose.x);
    EXPECT_EQ(ea.storage.slots[i].pose.y, eb.storage.slots[i].pose.y);
    EXPECT_EQ(ea.storage.slots[i].pose.yaw, eb.storage.slots[i].pose.yaw);
  }
  const ManipulatorSpec& ma = a.manipulator;
  const ManipulatorSpec& mb = b.manipulator;
  EXPECT_EQ(ma.footprint, mb.footprint);
  EXPECT_EQ(ma.reach, mb.reach);
  EXPECT_EQ(ma.approach_standoff, mb.approach_standoff);
  EXPECT_EQ(ma.approach_positions, mb.approach_positions);
  EXPECT_EQ(ma.max_speed, mb.max_speed);
  EXPECT_EQ(ma.start.x, mb.start.x);
  EXPECT_EQ(ma.start.y, mb.start.y);
  EXPECT_EQ(ma.start.yaw, mb.start.yaw);
  EXPECT_EQ(a.crane.workspace.min, b.crane.workspace.min);
  EXPECT_EQ(a.crane.workspace.max, b.crane.workspace.max);
  EXPECT_EQ(a.crane.max_reposition, b.crane.max_reposition);
  EXPECT_EQ(a.planner.graph, b.planner.graph);
  EXPECT_EQ(a.planner.search, b.planner.search);
  EXPECT_EQ(a.planner.internal_rule, b.planner.internal_rule);
  EXPECT_EQ(a.planner.seed, b.planner.seed);
  EXPECT_EQ(a.planner.manipulation_cost, b.planner.manipulation_cost);
  EXPECT_EQ(a.planner.time_limit, b.planner.time_limit);
}

void expectRoundTrip(const GoalSpec& goal)
{
  const std::string text = goalToYaml(goal);
  const GoalParseResult back = parseGoalString(text, "<round trip>");
  ASSERT_TRUE(back.outcome.ok()) << back.outcome.message << allErrors(back) << "\n" << text;
  EXPECT_EQ(back.goal.source, "<round trip>");
  expectSameGoal(goal, back.goal);
  EXPECT_EQ(goalToYaml(back.goal), text);
}

LatticeOptions latticeOptions(int w, int h)
{
  LatticeOptions o;
  o.width = w;
  o.height = h;
  return o;
}

// ---------------------------------------------------------------- invalid corpus

TEST(GoalParser, InvalidCorpusFirstErrorIsTheExpectedOne)
{
  const std::vector<std::string> files = filesIn(DATA + "/invalid", ".yaml");
  EXPECT_GE(files.size(), 30u);
  for (const std::string& path : files)
  {
    SCOPED_TRACE(path);
    const std::string expected_path = path.substr(0, path.size() - 5) + ".expected";
    ASSERT_TRUE(fs::exists(expected_path)) << "missing " << expected_path;
    std::string expected = readText(expected_path);
    while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r'))
      expected.pop_back();
    expected = replaceAll(expected, "{file}", path);

    GoalParseResult r;
    ASSERT_NO_THROW(r = parseGoalFile(path));
    EXPECT_EQ(r.outcome.code, StatusCode::INVALID_GOAL);
    ASSERT_FALSE(r.errors.empty());
    EXPECT_EQ(r.errors.front().str(), expected) << allErrors(r);
    EXPECT_NE(r.outcome.message.find(r.errors.front().str()), std::string::npos);
    for (const GoalError& e : r.errors)
    {
      EXPECT_EQ(e.file, path);
      EXPECT_EQ(e.str().compare(0, path.size() + 1, path + ":"), 0) << e.str();
    }
    EXPECT_TRUE(r.goal.structure.nodes.empty()) << "an invalid goal must not be handed out";
    EXPECT_EQ(r.goal.source, path);
  }
}

TEST(GoalParser, EveryExpectedFileHasAGoalFile)
{
  for (const std::string& path : filesIn(DATA + "/invalid", ".expected"))
    EXPECT_TRUE(fs::exists(path.substr(0, path.size() - 9) + ".yaml")) << path;
}

TEST(GoalParser, ValidFilesParse)
{
  for (const std::string& path : filesIn(DATA + "/valid", ".yaml"))
  {
    const GoalParseResult r = parseGoalFile(path);
    EXPECT_TRUE(r.outcome.ok()) << path << allErrors(r);
    EXPECT_TRUE(r.errors.empty());
  }
}

TEST(GoalParser, MissingFileIsAClearError)
{
  const std::string path = DATA + "/no/such/goal.yaml";
  const GoalParseResult r = parseGoalFile(path);
  EXPECT_EQ(r.outcome.code, StatusCode::INVALID_GOAL);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].str(), path + ": cannot open the file: No such file or directory");
  EXPECT_EQ(r.outcome.message, r.errors[0].str());
}

TEST(GoalParser, DirectoryIsAClearError)
{
  const GoalParseResult r = parseGoalFile(DATA);
  EXPECT_EQ(r.outcome.code, StatusCode::INVALID_GOAL);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].str(), DATA + ": cannot read the file: Is a directory");
}

TEST(GoalParser, CollectsAllErrorsNotJustTheFirst)
{
  std::string text = readText(DATA + "/valid/minimal.yaml");
  text = replaceAll(text, "graph: extended", "graph: full");
  text = replaceAll(text, "search: lazy", "search: lazy\n  time_limit: -3\n  colour: red");
  text = replaceAll(text, "{id: n2, position: [2, 2, 0.5]}", "{id: n2, position: [2, 2]}");
  const GoalParseResult r = parseGoalString(text, "multi.yaml");
  ASSERT_EQ(r.errors.size(), 4u) << allErrors(r);
  EXPECT_EQ(r.errors[0].field, "structure.nodes[2].position");
  EXPECT_EQ(r.errors[1].field, "planner.colour");
  EXPECT_EQ(r.errors[2].field, "planner.graph");
  EXPECT_EQ(r.errors[3].field, "planner.time_limit");
  EXPECT_NE(r.outcome.message.find("(and 3 more errors)"), std::string::npos);
}

TEST(GoalParser, StopsAfterFiftyErrors)
{
  std::string text = "name: many\nstructure:\n  nodes:\n";
  for (int i = 0; i < 80; ++i)
    text += "    - {id: n" + std::to_string(i) + ", position: [x, 0, 0.5]}\n";
  const GoalParseResult r = parseGoalString(text, "many.yaml");
  ASSERT_EQ(r.errors.size(), 51u);
  EXPECT_EQ(r.errors.back().str(), "many.yaml: too many errors; stopped after 50");
}

TEST(GoalParser, ErrorStringLeavesOutUnknownParts)
{
  GoalError e{"f.yaml", 3, 7, "placement.x", "expected a number, found 'a'"};
  EXPECT_EQ(e.str(), "f.yaml:3:7: placement.x: expected a number, found 'a'");
  e.column = 0;
  EXPECT_EQ(e.str(), "f.yaml:3: placement.x: expected a number, found 'a'");
  e.line = 0;
  e.field.clear();
  EXPECT_EQ(e.str(), "f.yaml: expected a number, found 'a'");
}

TEST(GoalParser, NeverThrowsOnDamagedText)
{
  const std::string text = readText(SCENARIOS + "/four_square_lattice.yaml");
  ASSERT_FALSE(text.empty());
  unsigned state = 12345;
  for (std::size_t cut = 0; cut < text.size(); cut += 23)
  {
    std::string damaged = text.substr(0, cut);
    std::string mutated = text;
    state = state * 1103515245u + 12345u;
    mutated[(state >> 8) % mutated.size()] = "[]{}:,-\"'&*!|> \t\n#x0"[(state >> 20) % 21];
    for (const std::string& t : {damaged, mutated})
    {
      GoalParseResult r;
      ASSERT_NO_THROW(r = parseGoalString(t, "damaged.yaml"));
      EXPECT_TRUE(r.outcome.code == StatusCode::SUCCESS ||
                  r.outcome.code == StatusCode::INVALID_GOAL);
      EXPECT_EQ(r.outcome.ok(), r.errors.empty());
    }
  }
  for (const char* t : {"&a [*a]", "{", "]", "? [a]: b", "name: !!binary AAAA", "\xff\xfe"})
  {
    GoalParseResult r;
    ASSERT_NO_THROW(r = parseGoalString(t, "odd.yaml"));
    EXPECT_EQ(r.outcome.code, StatusCode::INVALID_GOAL) << t;
  }
}

// ---------------------------------------------------------------- scenarios

TEST(GoalParser, ScenariosParse)
{
  const struct
  {
    const char* file;
    std::size_t nodes;
    std::size_t beams;
  } cases[] = {{"single_square.yaml", 4, 4},
               {"two_squares.yaml", 6, 7},
               {"four_square_lattice.yaml", 9, 12}};
  for (const auto& c : cases)
  {
    const std::string path = SCENARIOS + "/" + c.file;
    const GoalParseResult r = parseGoalFile(path);
    ASSERT_TRUE(r.outcome.ok()) << path << allErrors(r);
    EXPECT_EQ(r.goal.source, path);
    EXPECT_EQ(r.goal.structure.nodes.size(), c.nodes);
    EXPECT_EQ(r.goal.structure.beams.size(), c.beams);
    EXPECT_EQ(r.goal.environment.storage.slots.size(), c.nodes + c.beams);
    EXPECT_GE(r.goal.environment.obstacles.size(), 2u);
    for (const NodeSpec& n : r.goal.structure.nodes)
      EXPECT_GT(n.line, 0);
    for (const BeamSpec& b : r.goal.structure.beams)
      EXPECT_GT(b.line, 0);
  }
}

TEST(GoalParser, DefaultsApplyWhenOptionalFieldsAreLeftOut)
{
  const GoalParseResult r = parseGoalFile(DATA + "/valid/minimal.yaml");
  ASSERT_TRUE(r.outcome.ok()) << allErrors(r);
  const GoalSpec defaults;
  EXPECT_EQ(r.goal.structure.node_size, defaults.structure.node_size);
  EXPECT_EQ(r.goal.manipulator.reach, defaults.manipulator.reach);
  EXPECT_EQ(r.goal.planner.time_limit, defaults.planner.time_limit);
  EXPECT_EQ(r.goal.environment.obstacles[0].height, 1.0);
  EXPECT_EQ(r.goal.crane.workspace.min, r.goal.environment.bounds.min);
  EXPECT_EQ(r.goal.crane.workspace.max, r.goal.environment.bounds.max);
  EXPECT_EQ(r.goal.structure.nodes[0].line, 6);
}

// ---------------------------------------------------------------- writer

TEST(GoalWriter, ScenariosRoundTrip)
{
  for (const char* file : {"single_square.yaml", "two_squares.yaml", "four_square_lattice.yaml"})
  {
    SCOPED_TRACE(file);
    const GoalParseResult r = parseGoalFile(SCENARIOS + "/" + file);
    ASSERT_TRUE(r.outcome.ok()) << allErrors(r);
    expectRoundTrip(r.goal);
  }
}

TEST(GoalWriter, LatticesRoundTrip)
{
  const int sizes[][3] = {{1, 1, 0}, {2, 2, 0}, {10, 10, 0}, {3, 2, 6}};
  for (const auto& s : sizes)
  {
    LatticeOptions o = latticeOptions(s[0], s[1]);
    o.obstacles = s[2];
    o.seed = 7;
    GoalSpec g;
    ASSERT_TRUE(makeLatticeGoal(o, g).ok());
    expectRoundTrip(g);
  }
}

TEST(GoalWriter, AwkwardValuesRoundTrip)
{
  GoalSpec g;
  ASSERT_TRUE(makeLatticeGoal(latticeOptions(1, 1), g).ok());
  g.name = "a name: with \"quotes\", #hash and\ttab";
  g.placement.yaw = 0.1 + 0.2;  // not a short decimal
  g.placement.x += 1e-7;
  g.manipulator.start.yaw = -M_PI;
  g.planner.seed = 4294967295u;
  g.planner.graph = "base";
  g.planner.search = "eager";
  g.planner.internal_rule = "closed_cell";
  expectRoundTrip(g);
}

// ---------------------------------------------------------------- lattice

TEST(Lattice, ComponentCounts)
{
  const int cases[][3] = {{1, 1, 8}, {2, 1, 13}, {2, 2, 21}, {10, 10, 341}};
  for (const auto& c : cases)
  {
    GoalSpec g;
    const Outcome o = makeLatticeGoal(latticeOptions(c[0], c[1]), g);
    ASSERT_TRUE(o.ok()) << o.message;
    EXPECT_EQ(g.structure.nodes.size(), static_cast<std::size_t>((c[0] + 1) * (c[1] + 1)));
    EXPECT_EQ(g.structure.nodes.size() + g.structure.beams.size(), static_cast<std::size_t>(c[2]));
    EXPECT_EQ(g.environment.storage.slots.size(), static_cast<std::size_t>(c[2]));
    EXPECT_EQ(g.name, "lattice_" + std::to_string(c[0]) + "x" + std::to_string(c[1]));
  }
}

TEST(Lattice, NamesPositionsAndOrder)
{
  GoalSpec g;
  ASSERT_TRUE(makeLatticeGoal(latticeOptions(2, 1), g).ok());
  std::vector<std::string> ids;
  for (const NodeSpec& n : g.structure.nodes)
    ids.push_back(n.id);
  for (const BeamSpec& b : g.structure.beams)
    ids.push_back(b.id);
  const std::vector<std::string> expected = {"n0_0",  "n1_0",  "n2_0",  "n0_1",  "n1_1",
                                             "n2_1",  "bx0_0", "bx1_0", "bx0_1", "bx1_1",
                                             "by0_0", "by1_0", "by2_0"};
  EXPECT_EQ(ids, expected);
  EXPECT_EQ(g.structure.nodes[4].position, (std::array<double, 3>{{2.0, 2.0, 0.5}}));
  EXPECT_EQ(g.structure.beams[1].nodes, (std::array<std::string, 2>{{"n1_0", "n2_0"}}));
  EXPECT_EQ(g.structure.beams[6].nodes, (std::array<std::string, 2>{{"n2_0", "n2_1"}}));
  // Margin 3 m on west, east and north; storage strip, then 3 m, then the structure.
  const double half = 0.5 * g.structure.node_size[0];
  EXPECT_DOUBLE_EQ(g.placement.x - half, 3.0);
  EXPECT_DOUBLE_EQ(g.environment.bounds.max[0] - (g.placement.x + 4.0 + half), 3.0);
  EXPECT_DOUBLE_EQ(g.environment.bounds.max[1] - (g.placement.y + 2.0 + half), 3.0);
  EXPECT_DOUBLE_EQ(g.placement.y - half - g.environment.storage.area.max[1], 3.0);
  EXPECT_GT(g.manipulator.start.y, g.environment.storage.area.max[1]);
  EXPECT_LT(g.manipulator.start.y, g.placement.y - half);
}

TEST(Lattice, GeneratedGoalsAlwaysValidate)
{
  for (int w = 1; w <= 5; ++w)
    for (int h = 1; h <= 4; ++h)
      for (double spacing : {0.5, 1.3, 2.0, 3.7})
        for (double margin : {1.0, 3.0})
          for (int obstacles : {0, 3})
          {
            LatticeOptions o = latticeOptions(w, h);
            o.spacing = spacing;
            o.margin = margin;
            o.obstacles = margin > 2.0 ? obstacles : 0;
            o.seed = static_cast<unsigned>(w * 100 + h);
            GoalSpec g;
            const Outcome made = makeLatticeGoal(o, g);
            ASSERT_TRUE(made.ok()) << made.message;
            const GoalParseResult r = parseGoalString(goalToYaml(g), "lattice.yaml");
            ASSERT_TRUE(r.outcome.ok())
                << w << "x" << h << " spacing " << spacing << " margin " << margin << allErrors(r);
          }
  for (const auto& wh : {std::make_pair(10, 10), std::make_pair(30, 2), std::make_pair(1, 40)})
  {
    GoalSpec g;
    LatticeOptions o = latticeOptions(wh.first, wh.second);
    o.obstacles = 10;
    ASSERT_TRUE(makeLatticeGoal(o, g).ok());
    const GoalParseResult r = parseGoalString(goalToYaml(g), "big.yaml");
    EXPECT_TRUE(r.outcome.ok()) << allErrors(r);
  }
}

TEST(Lattice, StorageGrowsWhenTheSlotsNeedIt)
{
  GoalSpec small;
  GoalSpec big;
  ASSERT_TRUE(makeLatticeGoal(latticeOptions(1, 1), small).ok());
  ASSERT_TRUE(makeLatticeGoal(latticeOptions(10, 10), big).ok());
  // 1x1 (8.3 m wide room): three columns; 4 nodes and 4 beams fill 4.0 m of column.
  // The first slot of a column stands 0.8 m from the south wall (see below), the rest follow.
  EXPECT_NEAR(small.environment.storage.area.max[1], 4.85, 1e-9);
  EXPECT_GT(big.environment.storage.area.max[1], small.environment.storage.area.max[1]);
  // Every slot can be emptied by a skid-steer base: at the pick pose backed out by
  // approach_standoff, the robot turns round with the component (a disc of the carried beam's
  // reach) clear of every other stored component and inside the room, and the lane north of it
  // (as wide as the carried beam) holds no slot.
  for (const GoalSpec* g : {&small, &big})
  {
    const auto& slots = g->environment.storage.slots;
    const double d = g->manipulator.approach_standoff;
    const double beam = 2.0 - g->structure.node_size[0];
    const double reach = std::hypot(d + 0.05, 0.5 * beam);
    auto half = [&](const std::string& id) { return id[0] == 'n' ? 0.15 : 0.5 * beam; };
    for (const auto& a : slots)
    {
      const double ux = -std::sin(a.pose.yaw), uy = std::cos(a.pose.yaw);  // slot +y: the lane
      const double bx = a.pose.x + 2.0 * d * ux, by = a.pose.y + 2.0 * d * uy;
      EXPECT_GE(bx - reach, g->environment.bounds.min[0]) << a.component;
      // The base turns in place level with the slot (to face it, and to leave the lane): its
      // half-diagonal clears the south wall by 0.15 m.
      const double base_radius =
          0.5 * std::hypot(g->manipulator.footprint[0], g->manipulator.footprint[1]);
      EXPECT_GE(a.pose.y - base_radius, g->environment.bounds.min[1] + 0.15 - 1e-9) << a.component;
      EXPECT_LE(bx + reach, g->environment.bounds.max[0]) << a.component;
      for (const auto& b : slots)
      {
        if (&a == &b)
          continue;
        // Slot boxes lie along y: half width 0.05 (beams) / 0.15 (nodes) across, half length along.
        const double hx = b.component[0] == 'n' ? 0.15 : 0.05;
        const double hy = half(b.component);
        const double ex = std::max(0.0, std::fabs(b.pose.x - bx) - hx);
        const double ey = std::max(0.0, std::fabs(b.pose.y - by) - hy);
        EXPECT_GT(std::hypot(ex, ey), reach) << a.component << " turning near " << b.component;
        if (b.pose.y > by)
        {
          EXPECT_GT(std::fabs(b.pose.x - bx) - hx, 0.5 * beam)
              << a.component << "'s lane is blocked by " << b.component;
        }
      }
    }
  }
}

TEST(Lattice, SameSeedSameGoal)
{
  LatticeOptions o = latticeOptions(3, 3);
  o.obstacles = 5;
  o.seed = 42;
  GoalSpec a;
  GoalSpec b;
  GoalSpec c;
  ASSERT_TRUE(makeLatticeGoal(o, a).ok());
  ASSERT_TRUE(makeLatticeGoal(o, b).ok());
  o.seed = 43;
  ASSERT_TRUE(makeLatticeGoal(o, c).ok());
  EXPECT_EQ(goalToYaml(a), goalToYaml(b));
  EXPECT_NE(goalToYaml(a), goalToYaml(c));
  EXPECT_EQ(a.environment.obstacles.size(), 5u);
}

TEST(Lattice, BadOptionsAreInvalidRequests)
{
  struct Case
  {
    const char* option;
    void (*apply)(LatticeOptions&);
  };
  const Case cases[] = {
      {"width", [](LatticeOptions& o) { o.width = 0; }},
      {"width", [](LatticeOptions& o) { o.width = 65; }},
      {"height", [](LatticeOptions& o) { o.height = -1; }},
      {"spacing", [](LatticeOptions& o) { o.spacing = 0.3; }},
      {"spacing", [](LatticeOptions& o) { o.spacing = std::nan(""); }},
      {"node_height", [](LatticeOptions& o) { o.node_height = 0.0; }},
      {"margin", [](LatticeOptions& o) { o.margin = 0.5; }},
      {"storage_depth", [](LatticeOptions& o) { o.storage_depth = 0.0; }},
      {"obstacles", [](LatticeOptions& o) { o.obstacles = -1; }},
      {"obstacles", [](LatticeOptions& o) { o.obstacles = 100000; }},
      // No free floor outside the keep-out zones with a 1 m margin.
      {"obstacles", [](LatticeOptions& o) { o.margin = 1.0, o.obstacles = 20; }},
  };
  for (const Case& c : cases)
  {
    LatticeOptions o;
    c.apply(o);
    GoalSpec g;
    g.name = "untouched";
    const Outcome out = makeLatticeGoal(o, g);
    EXPECT_EQ(out.code, StatusCode::INVALID_REQUEST) << c.option;
    EXPECT_EQ(out.message.compare(0, std::string(c.option).size(), c.option), 0) << out.message;
    EXPECT_EQ(g.name, "untouched");
  }
}

}  // namespace
}  // namespace asm_planner
