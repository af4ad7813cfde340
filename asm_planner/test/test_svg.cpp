// SVG drawings of a hand-made goal and plan: well-formed enough, labelled, deterministic.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <limits>
#include <string>

#include "asm_planner/assembly_model.h"
#include "asm_planner/plan.h"
#include "asm_planner/svg.h"

using namespace asm_planner;

namespace
{
/// A single 2 m square (4 nodes, 4 beams) in an 8 x 6 m room with two obstacles.
GoalSpec squareGoal()
{
  GoalSpec g;
  g.name = "square & <test>";
  g.structure.nodes = {{"n0", {{0, 0, 0.5}}, 0},
                       {"n1", {{2, 0, 0.5}}, 0},
                       {"n2", {{2, 2, 0.5}}, 0},
                       {"n3", {{0, 2, 0.5}}, 0}};
  g.structure.beams = {{"b01", {{"n0", "n1"}}, 0},
                       {"b12", {{"n1", "n2"}}, 0},
                       {"b23", {{"n2", "n3"}}, 0},
                       {"b30", {{"n3", "n0"}}, 0}};
  g.placement = {3.0, 2.5, 0.0};
  g.environment.bounds.min = {{0.0, 0.0}};
  g.environment.bounds.max = {{8.0, 6.0}};
  g.environment.wall_thickness = 0.2;
  ObstacleSpec crate;
  crate.id = "crate<1>";
  crate.center = {{1.0, 4.5}};
  crate.size = {{1.0, 0.6}};
  ObstacleSpec pillar;
  pillar.id = "pillar";
  pillar.center = {{7.0, 4.0}};
  pillar.size = {{0.4, 0.4}};
  pillar.yaw = 0.4;
  g.environment.obstacles = {crate, pillar};
  g.environment.storage.area.min = {{0.3, 0.3}};
  g.environment.storage.area.max = {{7.7, 1.3}};
  const char* ids[] = {"n0", "n1", "n2", "n3", "b01", "b12", "b23", "b30"};
  for (int i = 0; i < 8; ++i)
  {
    const double x = i < 4 ? 0.6 + 0.5 * i : 1.3 + 1.8 * (i - 4);
    const double y = i < 4 ? 1.05 : 0.55;
    g.environment.storage.slots.push_back({ids[i], {x, y, 0.0}});
  }
  g.manipulator.start = {6.5, 2.0, M_PI / 2};
  g.crane.workspace.min = {{0.5, 1.5}};
  g.crane.workspace.max = {{7.5, 5.5}};
  return g;
}

/// Three steps: straight segments only, waypoints, and a braced beam.
Plan threeSteps(const AssemblyModel& model)
{
  Plan plan;
  plan.goal_name = model.goal().name;
  plan.graph = "extended";
  plan.search = "lazy";
  plan.cost_model = "proxy";
  Pose2D robot = model.goal().manipulator.start;
  const int order[] = {model.indexOf("n0"), model.indexOf("n1"), model.indexOf("b01")};
  for (int k = 0; k < 3; ++k)
  {
    const Component& c = model.component(order[k]);
    PlanStep s;
    s.component = c.index;
    s.component_id = c.id;
    s.robot_from = robot;
    s.storage = c.storage;
    s.approach_pose = c.approaches[0];
    s.cost = 3.0 + k;
    if (k >= 1)
    {
      s.retrieve_path = {robot, {robot.x, c.pick.y, 0.0}, c.pick};
      s.install_path = {c.pick, {c.pick.x, s.approach_pose.y, 0.0}, s.approach_pose};
    }
    if (k == 2)
    {
      s.brace.needed = true;
      s.brace.component = c.index;
      s.brace.hook = {c.center[0], c.center[1], 0.0};
      s.reposition.needed = true;
      s.reposition.hook = s.brace.hook;
      s.reposition.dx = 0.2;
      s.reposition.dy = -0.1;
    }
    plan.cost += s.cost;
    robot = s.approach_pose;
    plan.steps.push_back(s);
  }
  return plan;
}

std::size_t count(const std::string& text, const std::string& what)
{
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

/// Starts with <svg, ends with </svg>, balanced groups, no non-finite numbers.
void expectWellFormedEnough(const std::string& svg)
{
  ASSERT_FALSE(svg.empty());
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  std::string trimmed = svg;
  while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.back())))
    trimmed.pop_back();
  EXPECT_GE(trimmed.size(), 6u);
  EXPECT_EQ(trimmed.substr(trimmed.size() - 6), "</svg>");
  EXPECT_EQ(count(svg, "<svg"), 1u);
  EXPECT_EQ(count(svg, "<g ") + count(svg, "<g>"), count(svg, "</g>"));
  EXPECT_EQ(count(svg, "<text"), count(svg, "</text>"));
  EXPECT_EQ(count(svg, "nan"), 0u);
  EXPECT_EQ(count(svg, "inf"), 0u);
  // Every '&' starts an entity.
  for (std::size_t at = svg.find('&'); at != std::string::npos; at = svg.find('&', at + 1))
  {
    const std::size_t semi = svg.find(';', at);
    ASSERT_NE(semi, std::string::npos);
    const std::string entity = svg.substr(at, semi - at + 1);
    EXPECT_TRUE(entity == "&amp;" || entity == "&lt;" || entity == "&gt;" || entity == "&quot;" ||
                entity == "&apos;")
        << entity;
  }
}
}  // namespace

TEST(Svg, PlanDrawing)
{
  const AssemblyModel model(squareGoal());
  const Plan plan = threeSteps(model);
  const std::string svg = planToSvg(plan, model);
  expectWellFormedEnough(svg);
  EXPECT_EQ(count(svg, "class=\"step-label\""), plan.steps.size());
  for (std::size_t i = 1; i <= plan.steps.size(); ++i)
    EXPECT_NE(svg.find(">" + std::to_string(i) + "</text>"), std::string::npos) << i;
  EXPECT_NE(svg.find("pillar"), std::string::npos);
  EXPECT_NE(svg.find("crate&lt;1&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("crate<1>"), std::string::npos);
  EXPECT_NE(svg.find("square &amp; &lt;test&gt;"), std::string::npos);
  EXPECT_NE(svg.find("3 steps, cost 12.000"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"retrieve-path\""), 3u);
  EXPECT_EQ(count(svg, "class=\"install-path\""), 3u);
  EXPECT_EQ(count(svg, "class=\"crane-hook\""), 1u);
  EXPECT_EQ(count(svg, "class=\"approach\""), 3u);
  // Step colours cycle from the first palette entry.
  EXPECT_NE(svg.find("#1f77b4"), std::string::npos);
  EXPECT_NE(svg.find("#2ca02c"), std::string::npos);
  EXPECT_EQ(planToSvg(plan, model), svg);
}

TEST(Svg, OptionsAndEmptyPlan)
{
  const AssemblyModel model(squareGoal());
  SvgOptions options;
  options.scale = 20.0;
  options.show_paths = false;
  options.show_approaches = false;
  options.title = "custom title";
  const Plan plan = threeSteps(model);
  const std::string svg = planToSvg(plan, model, options);
  expectWellFormedEnough(svg);
  EXPECT_EQ(count(svg, "class=\"retrieve-path\""), 0u);
  EXPECT_EQ(count(svg, "class=\"approach\""), 0u);
  EXPECT_NE(svg.find("custom title"), std::string::npos);
  EXPECT_EQ(count(svg, "class=\"step-label\""), 3u);

  const std::string empty = planToSvg(Plan{}, model);
  expectWellFormedEnough(empty);
  EXPECT_EQ(count(empty, "class=\"step-label\""), 0u);
  EXPECT_NE(empty.find("0 steps"), std::string::npos);
}

TEST(Svg, NonFiniteInputStaysFinite)
{
  const AssemblyModel model(squareGoal());
  Plan plan = threeSteps(model);
  plan.cost = std::nan("");
  plan.steps[1].retrieve_path[1].x = std::numeric_limits<double>::infinity();
  plan.steps[0].approach_pose.y = std::nan("");
  SvgOptions options;
  options.scale = -1.0;
  const std::string svg = planToSvg(plan, model, options);
  expectWellFormedEnough(svg);
  EXPECT_EQ(count(svg, "class=\"step-label\""), 3u);
}

TEST(Svg, GoalDrawing)
{
  const AssemblyModel model(squareGoal());
  const std::string svg = goalToSvg(model);
  expectWellFormedEnough(svg);
  EXPECT_EQ(count(svg, "class=\"step-label\""), 0u);
  EXPECT_NE(svg.find("pillar"), std::string::npos);
  EXPECT_NE(svg.find("crate&lt;1&gt;"), std::string::npos);
  EXPECT_NE(svg.find("8 components (4 nodes, 4 beams)"), std::string::npos);
  EXPECT_NE(svg.find("class=\"crane-workspace\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"storage-area\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"robot-start\""), std::string::npos);
  for (const Component& c : model.components())
    EXPECT_NE(svg.find(">" + c.id + "</text>"), std::string::npos) << c.id;
  EXPECT_EQ(goalToSvg(model), svg);
}
