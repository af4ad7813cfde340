#include "asm_planner/svg.h"

#include "svg_writer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace asm_planner
{
namespace
{
using namespace svg_detail;
/// Step colours (a colour-blind-friendly categorical palette); step i uses PALETTE[(i-1) % 10].
constexpr const char* PALETTE[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                   "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#393b79"};
constexpr int PALETTE_SIZE = sizeof(PALETTE) / sizeof(PALETTE[0]);

constexpr double PLAN_LEGEND_WIDTH = 720.0;  ///< pixels the plan legend needs
constexpr double GOAL_LEGEND_WIDTH = 440.0;  ///< pixels the goal legend needs

const char* stepColour(std::size_t step_index)
{
  return PALETTE[step_index % PALETTE_SIZE];
}

/// The model index of a step's component (by index, else by id), or -1.
int stepComponent(const PlanStep& step, const AssemblyModel& model)
{
  if (step.component >= 0 && step.component < model.size())
    return step.component;
  return model.indexOf(step.component_id);
}

std::array<Pt, 4> componentBox(const Component& c, const Pose2D* at = nullptr)
{
  if (at)
    return boxCorners(at->x, at->y, c.size[0], c.size[1], at->yaw);
  return boxCorners(c.center[0], c.center[1], c.size[0], c.size[1], c.yaw);
}

/// Where the robot drives in a step: waypoints, starting from `from` when they do not already.
std::vector<Pt> drive(const Pose2D& from, const std::vector<Pose2D>& waypoints, const Pose2D& to)
{
  std::vector<Pt> pts{{from.x, from.y}};
  if (waypoints.empty())
  {
    pts.push_back({to.x, to.y});
    return pts;
  }
  if (distance(from, waypoints.front()) < 1e-3)
    pts.clear();
  for (const Pose2D& p : waypoints)
    pts.push_back({p.x, p.y});
  return pts;
}

Extent extentOf(const AssemblyModel& model, const Plan* plan)
{
  const GoalSpec& g = model.goal();
  const EnvironmentSpec& env = g.environment;
  Extent e;
  if (hasArea(env.bounds))
  {
    const double t = std::max(0.0, env.wall_thickness);
    e.add(env.bounds.min[0] - t, env.bounds.min[1] - t);
    e.add(env.bounds.max[0] + t, env.bounds.max[1] + t);
  }
  e.add(env.storage.area);
  e.add(g.crane.workspace);
  for (const ObstacleSpec& o : env.obstacles)
    for (const Pt& p : boxCorners(o.center[0], o.center[1], o.size[0], o.size[1], o.yaw))
      e.add(p.x, p.y);
  for (const Component& c : model.components())
  {
    for (const Pt& p : componentBox(c))
      e.add(p.x, p.y);
    for (const Pt& p : componentBox(c, &c.storage))
      e.add(p.x, p.y);
  }
  const auto& fp = g.manipulator.footprint;
  for (const Pt& p : boxCorners(g.manipulator.start.x, g.manipulator.start.y, fp[0], fp[1],
                                g.manipulator.start.yaw))
    e.add(p.x, p.y);
  if (plan)
  {
    for (const PlanStep& s : plan->steps)
    {
      e.add(s.robot_from.x, s.robot_from.y);
      e.add(s.approach_pose.x, s.approach_pose.y);
      for (const Pose2D& p : s.retrieve_path)
        e.add(p.x, p.y);
      for (const Pose2D& p : s.install_path)
        e.add(p.x, p.y);
    }
  }
  return e;
}

/// A robot footprint at `pose` with a heading arrow.
void drawRobot(SvgWriter& w, const Pose2D& pose, const std::array<double, 2>& footprint,
               const std::string& cls, const std::string& colour, bool filled)
{
  const double len = footprint[0], wid = footprint[1];
  w.group(cls);
  w.polygon(boxCorners(pose.x, pose.y, len, wid, pose.yaw),
            std::string("fill=\"") + (filled ? "#ffffff" : "none") + "\" fill-opacity=\"0.6\" " +
                "stroke=\"" + colour + "\" stroke-width=\"" + w.px(1.5) + "\"");
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double head = std::min(0.25, 0.4 * std::max(wid, 0.1));
  const Pt centre{pose.x, pose.y};
  const Pt base{pose.x + 0.5 * len * c, pose.y + 0.5 * len * s};
  const Pt tip{base.x + head * c, base.y + head * s};
  w.line(centre, base,
         "stroke=\"" + colour + "\" stroke-width=\"" + w.px(1.5) + "\" stroke-linecap=\"round\"");
  const std::array<Pt, 3> arrow{{tip,
                                 {base.x - 0.5 * head * s, base.y + 0.5 * head * c},
                                 {base.x + 0.5 * head * s, base.y - 0.5 * head * c}}};
  w.polygon(arrow, "fill=\"" + colour + "\"");
  w.endGroup();
}

/// Everything a goal has: floor, storage, crane workspace, walls, obstacles, slots, target.
void drawGoalLayers(SvgWriter& w, const AssemblyModel& model, bool light_target)
{
  const GoalSpec& g = model.goal();
  const EnvironmentSpec& env = g.environment;
  const Rect& b = env.bounds;
  const bool has_room = hasArea(b);
  if (has_room)
    w.rect(b, "class=\"floor\" fill=\"#f3f1ec\"");

  const Rect& area = env.storage.area;
  if (hasArea(area))
    w.rect(area,
           "class=\"storage-area\" fill=\"url(#hatch-world)\" stroke=\"#c9b26a\" "
           "stroke-width=\"" +
               w.px(1.0) + "\"");

  const Rect& ws = g.crane.workspace;
  if (hasArea(ws))
    w.rect(ws, "class=\"crane-workspace\" fill=\"none\" stroke=\"#4a6fa5\" stroke-width=\"" +
                   w.px(1.5) + "\" stroke-dasharray=\"" + w.px(8) + " " + w.px(5) + "\"");

  const double t = env.wall_thickness;
  if (has_room && std::isfinite(t) && t > 0.0)
  {
    w.group("walls");
    const double x0 = b.min[0], y0 = b.min[1], x1 = b.max[0], y1 = b.max[1];
    const Rect walls[4] = {{{{x0 - t, y0 - t}}, {{x1 + t, y0}}},
                           {{{x0 - t, y1}}, {{x1 + t, y1 + t}}},
                           {{{x0 - t, y0}}, {{x0, y1}}},
                           {{{x1, y0}}, {{x1 + t, y1}}}};
    for (const Rect& r : walls)
      w.rect(r, "fill=\"#3b3b3b\"");
    w.endGroup();
  }

  w.group("obstacles");
  for (const ObstacleSpec& o : env.obstacles)
    w.polygon(boxCorners(o.center[0], o.center[1], o.size[0], o.size[1], o.yaw),
              "fill=\"#a3a3a3\" stroke=\"#5c5c5c\" stroke-width=\"" + w.px(1.0) + "\"");
  w.endGroup();

  w.group("storage-slots");
  for (const StorageSlotSpec& slot : env.storage.slots)
  {
    const int c = model.indexOf(slot.component);
    if (c < 0)
      continue;
    w.polygon(componentBox(model.component(c), &slot.pose),
              "fill=\"none\" stroke=\"#8a7a45\" stroke-width=\"" + w.px(0.75) + "\"");
  }
  w.endGroup();

  w.group("target");
  const std::string target_style =
      light_target ? "fill=\"#dfe5ec\" stroke=\"#9aa8b8\" stroke-width=\"" + w.px(0.75) + "\""
                   : "fill=\"#b9c6d6\" stroke=\"#5d7089\" stroke-width=\"" + w.px(1.0) + "\"";
  for (int pass = 0; pass < 2; ++pass)  // beams under nodes
    for (const Component& c : model.components())
      if ((c.kind == ComponentKind::BEAM) == (pass == 0))
        w.polygon(componentBox(c), target_style);
  w.endGroup();

  drawRobot(w, g.manipulator.start, g.manipulator.footprint, "robot-start", "#222222", true);
}

/// Canvas-space labels every view has: obstacle ids, component ids, the start.
/// Component ids sit beside their component, at least `min_offset` pixels from its centre:
/// across beams, diagonally off nodes (into the cells of a lattice).
void drawGoalLabels(SvgWriter& w, const AssemblyModel& model, bool show_ids, double min_offset)
{
  const GoalSpec& g = model.goal();
  w.group("obstacle-labels");
  for (const ObstacleSpec& o : g.environment.obstacles)
    w.text(w.canvas(o.center[0], o.center[1]), 10.0, o.id,
           "class=\"obstacle-id\" fill=\"#1e1e1e\"");
  w.endGroup();
  if (show_ids)
  {
    w.group("component-labels");
    for (const Component& c : model.components())
    {
      const bool beam = c.kind == ComponentKind::BEAM;
      const double dir = c.yaw + (beam ? M_PI / 2 : M_PI / 4);
      const double half = beam ? 0.5 * c.size[1] : 0.5 * std::hypot(c.size[0], c.size[1]);
      const double offset = std::max(half * w.scale() + 3.0, min_offset);
      const double ux = std::cos(dir), uy = -std::sin(dir);  // canvas y points down
      Pt p = w.canvas(c.center[0], c.center[1]);
      p.x += offset * ux;
      p.y += (offset + 3.5 * std::fabs(uy)) * uy;  // clear half the text height
      const char* anchor = ux > 0.3 ? "start" : (ux < -0.3 ? "end" : "middle");
      w.text(p, 7.0, c.id, "class=\"component-id\" fill=\"#5d6b7a\"", anchor);
    }
    w.endGroup();
  }
  const Pose2D& s = g.manipulator.start;
  Pt p = w.canvas(s.x, s.y);
  p.y +=
      0.5 * std::max({g.manipulator.footprint[0], g.manipulator.footprint[1], 0.2}) * w.scale() + 9;
  w.text(p, 9.0, "start", "class=\"start-label\" fill=\"#222222\"");
}

/// The title, a subtitle and a legend of the symbols used, in the band above the drawing.
void drawHeader(SvgWriter& w, const std::string& title, const std::string& subtitle, bool plan)
{
  w.group("header");
  w.text({12, 16.4}, 16.0, title, "class=\"title\" font-weight=\"bold\" fill=\"#111111\"", "start");
  w.text({12, 35.2}, 11.0, subtitle, "class=\"subtitle\" fill=\"#444444\"", "start");
  double x = 12.0;
  const double y = 55.0;
  const std::string dark = "stroke=\"#333333\" stroke-width=\"1.5\"";
  auto label = [&](const std::string& text)
  {
    w.text({x, y}, 10.0, text, "fill=\"#333333\"", "start");
    x += 6.0 * static_cast<double>(text.size()) + 14.0;
  };
  auto box = [&](double half_w, double half_h, const std::string& style)
  {
    w.polygon(std::array<Pt, 4>{{{x, y - half_h},
                                 {x + 2 * half_w, y - half_h},
                                 {x + 2 * half_w, y + half_h},
                                 {x, y + half_h}}},
              style);
    x += 2 * half_w + 4;
  };
  if (plan)
  {
    w.line({x, y}, {x + 22, y}, dark + " stroke-dasharray=\"5 3\"");
    x += 26;
    label("retrieve");
    w.line({x, y}, {x + 22, y}, dark);
    x += 26;
    label("install");
    box(8, 4, "fill=\"none\" " + dark);
    label("approach");
    w.line({x, y - 4}, {x + 8, y + 4}, dark);
    w.line({x, y + 4}, {x + 8, y - 4}, dark);
    x += 12;
    label("brace hook");
  }
  box(9, 5, "fill=\"url(#hatch-px)\" stroke=\"#c9b26a\"");
  label("storage");
  box(9, 5, "fill=\"none\" stroke=\"#4a6fa5\" stroke-width=\"1.5\" stroke-dasharray=\"4 3\"");
  label("crane workspace");
  box(9, 5, "fill=\"#a3a3a3\" stroke=\"#5c5c5c\"");
  label("obstacle");
  w.endGroup();
}

std::string goalTitle(const AssemblyModel& model, const SvgOptions& options,
                      const std::string& fallback)
{
  if (!options.title.empty())
    return options.title;
  if (!fallback.empty())
    return fallback;
  return model.goal().name.empty() ? std::string("(unnamed goal)") : model.goal().name;
}

/// Canvas width the header needs (a generous estimate of the text widths).
double headerWidth(const std::string& title, const std::string& subtitle, double legend)
{
  const double text = std::max(24.0 + 10.0 * static_cast<double>(title.size()),
                               24.0 + 6.5 * static_cast<double>(subtitle.size()));
  return std::max(legend, std::min(text, 2000.0));
}

std::string componentSummary(const AssemblyModel& model)
{
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%d components (%d nodes, %d beams), %zu obstacles", model.size(),
                model.nodeCount(), model.size() - model.nodeCount(),
                model.goal().environment.obstacles.size());
  return buf;
}
}  // namespace

std::string planToSvg(const Plan& plan, const AssemblyModel& model, const SvgOptions& options)
{
  char buf[160];
  std::snprintf(buf, sizeof(buf), " \xe2\x80\x94 %zu steps, cost %.3f", plan.steps.size(),
                std::isfinite(plan.cost) ? plan.cost : 0.0);
  const std::string title = goalTitle(model, options, plan.goal_name) + buf;
  std::string subtitle = componentSummary(model);
  if (!plan.graph.empty() || !plan.search.empty() || !plan.cost_model.empty())
    subtitle += "; " + (plan.graph.empty() ? std::string("?") : plan.graph) + " graph, " +
                (plan.search.empty() ? std::string("?") : plan.search) + " search, " +
                (plan.cost_model.empty() ? std::string("?") : plan.cost_model) + " costs";
  SvgWriter w(options, extentOf(model, &plan), headerWidth(title, subtitle, PLAN_LEGEND_WIDTH));
  const std::vector<PlanStep>& steps = plan.steps;
  const std::array<double, 2>& footprint = model.goal().manipulator.footprint;
  w.begin();
  w.beginWorld();
  drawGoalLayers(w, model, true);

  if (options.show_paths)
  {
    w.group("paths");
    for (std::size_t i = 0; i < steps.size(); ++i)
    {
      const PlanStep& s = steps[i];
      const std::string colour = stepColour(i);
      const int c = stepComponent(s, model);
      const Pose2D pick = c >= 0 ? model.component(c).pick : s.storage;
      const std::vector<Pt> retrieve = drive(s.robot_from, s.retrieve_path, pick);
      const Pose2D install_from = s.retrieve_path.empty() ? pick : s.retrieve_path.back();
      const std::vector<Pt> install = drive(install_from, s.install_path, s.approach_pose);
      const std::string base = "stroke=\"" + colour + "\" stroke-width=\"" + w.px(2.0) +
                               "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
      w.polyline(retrieve, "class=\"retrieve-path\" " + base + " stroke-dasharray=\"" + w.px(6) +
                               " " + w.px(4) + "\"");
      w.polyline(install, "class=\"install-path\" " + base);
    }
    w.endGroup();
  }

  if (options.show_approaches)
  {
    w.group("approaches");
    for (std::size_t i = 0; i < steps.size(); ++i)
      drawRobot(w, steps[i].approach_pose, footprint, "approach", stepColour(i), false);
    w.endGroup();
  }

  w.group("installed");
  for (std::size_t i = 0; i < steps.size(); ++i)
  {
    const int c = stepComponent(steps[i], model);
    if (c < 0)
      continue;
    const std::string style = "fill=\"" + std::string(stepColour(i)) +
                              "\" fill-opacity=\"0.85\" stroke=\"#202020\" stroke-width=\"" +
                              w.px(0.75) + "\"";
    w.polygon(componentBox(model.component(c)), style);
  }
  w.endGroup();

  w.group("crane");
  for (std::size_t i = 0; i < steps.size(); ++i)
  {
    const PlanStep& s = steps[i];
    const std::string stroke =
        "stroke=\"" + std::string(stepColour(i)) + "\" stroke-width=\"" + w.px(2.5) + "\"";
    if (s.brace.needed)
    {
      // Arms reach past the step circle often drawn at the same place; a white halo under them.
      const double h = 13.0 / w.scale();
      const Pose2D& k = s.brace.hook;
      const std::string halo = "stroke=\"#ffffff\" stroke-width=\"" + w.px(5.0) + "\"";
      w.group("crane-hook");
      for (const std::string* style : {&halo, &stroke})
      {
        w.line({k.x - h, k.y - h}, {k.x + h, k.y + h}, *style + " stroke-linecap=\"round\"");
        w.line({k.x - h, k.y + h}, {k.x + h, k.y - h}, *style + " stroke-linecap=\"round\"");
      }
      w.endGroup();
    }
    if (s.reposition.needed && std::hypot(s.reposition.dx, s.reposition.dy) > 1e-6)
    {
      const Pose2D& k = s.reposition.hook;
      w.group("reposition");
      w.line({k.x, k.y}, {k.x + s.reposition.dx, k.y + s.reposition.dy},
             stroke + " stroke-dasharray=\"" + w.px(3) + " " + w.px(2) + "\"");
      w.circle({k.x + s.reposition.dx, k.y + s.reposition.dy}, 3.0 / w.scale(),
               "fill=\"" + std::string(stepColour(i)) + "\"");
      w.endGroup();
    }
  }
  w.endGroup();
  w.endGroup();  // world

  drawGoalLabels(w, model, options.show_ids, 10.0);
  w.group("step-labels");
  for (std::size_t i = 0; i < steps.size(); ++i)
  {
    const PlanStep& s = steps[i];
    const int c = stepComponent(s, model);
    const Pt p = c >= 0 ? w.canvas(model.component(c).center[0], model.component(c).center[1])
                        : w.canvas(s.approach_pose.x, s.approach_pose.y);
    const std::string number = std::to_string(i + 1);
    w.circle(p, number.size() > 2 ? 10.0 : 8.0,
             "fill=\"" + std::string(stepColour(i)) + "\" stroke=\"#ffffff\" stroke-width=\"1.5\"");
    w.text(p, 9.0, number, "class=\"step-label\" font-weight=\"bold\" fill=\"#ffffff\"");
  }
  w.endGroup();

  drawHeader(w, title, subtitle, true);
  w.end();
  return w.out();
}

std::string goalToSvg(const AssemblyModel& model, const SvgOptions& options)
{
  const std::string title = goalTitle(model, options, "");
  const std::string subtitle = componentSummary(model);
  SvgWriter w(options, extentOf(model, nullptr), headerWidth(title, subtitle, GOAL_LEGEND_WIDTH));
  w.begin();
  w.beginWorld();
  drawGoalLayers(w, model, false);
  w.endGroup();  // world
  drawGoalLabels(w, model, options.show_ids, 0.0);
  drawHeader(w, title, subtitle, false);
  w.end();
  return w.out();
}

}  // namespace asm_planner
