#include "asm_planner/lattice.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <vector>

#include "geometry2d.h"
#include "goal_internal.h"

namespace asm_planner
{
namespace
{
using geometry::OrientedBox;

constexpr int MAX_CELLS = 64;
constexpr double MIN_SPACING = 0.5;
constexpr double MAX_SPACING = 20.0;
constexpr double MAX_NODE_HEIGHT = 10.0;
constexpr double MAX_CARRY_HEIGHT = 1.5;  // below the generated walls (2 m) with a node on top
constexpr double MIN_MARGIN = 1.0;  // the robot (0.8 m wide) must fit between storage and structure
constexpr double MAX_MARGIN = 50.0;
constexpr double MIN_STORAGE_DEPTH = 0.5;
constexpr double MAX_STORAGE_DEPTH = 50.0;
constexpr int MAX_OBSTACLES = 200;
constexpr double SLOT_GAP = 0.3;             // free floor between stored components in a row
constexpr double LANE_CLEARANCE = 0.25;      // spare width of a storage lane (m)
constexpr double BACK_GAP = 0.3;             // between two storage columns back to back (m)
constexpr double WALL_CLEARANCE = 0.3;       // between a storage column and a wall (m)
constexpr double STORAGE_EDGE = 0.35;        // between the south wall and the first slot (m)
constexpr double TURN_CLEARANCE = 0.15;      // round the base turning at the first slot's pick pose
constexpr double STRUCTURE_CLEARANCE = 1.5;  // obstacle-free floor around the structure
constexpr double STORAGE_CLEARANCE = 1.0;    // obstacle-free floor around the storage area
constexpr double START_CLEARANCE = 0.5;      // obstacle-free floor around the robot start
constexpr int TRIES_PER_OBSTACLE = 500;

/// Uniform in [lo, hi) from the raw generator output (std distributions differ between
/// standard libraries; this keeps a seed's goal identical everywhere).
double uniform(std::mt19937& gen, double lo, double hi)
{
  return lo + (hi - lo) * (static_cast<double>(gen()) / 4294967296.0);
}

/// Rounds to micrometres so that sums like 3 * 0.7 print as 2.1.
double tidy(double v)
{
  return std::round(v * 1e6) / 1e6;
}

double centimetres(double v)
{
  return std::round(v * 100.0) / 100.0;
}

Outcome bad(const std::string& msg)
{
  return Outcome::failure(StatusCode::INVALID_REQUEST, msg);
}

std::string range(double lo, double hi)
{
  return detail::formatNumber(lo) + " and " + detail::formatNumber(hi);
}

Outcome checkOptions(const LatticeOptions& o, double node_size)
{
  using detail::formatNumber;
  if (o.width < 1 || o.width > MAX_CELLS)
    return bad("width must be between 1 and " + std::to_string(MAX_CELLS) + " cells, found " +
               std::to_string(o.width));
  if (o.height < 1 || o.height > MAX_CELLS)
    return bad("height must be between 1 and " + std::to_string(MAX_CELLS) + " cells, found " +
               std::to_string(o.height));
  if (!std::isfinite(o.spacing) || o.spacing < MIN_SPACING || o.spacing > MAX_SPACING)
    return bad("spacing must be between " + range(MIN_SPACING, MAX_SPACING) + " m (node size " +
               formatNumber(node_size) + " m plus a beam), found " + formatNumber(o.spacing));
  if (!std::isfinite(o.node_height) || o.node_height < 0.5 * node_size ||
      o.node_height > MAX_NODE_HEIGHT)
    return bad("node_height must be between " + range(0.5 * node_size, MAX_NODE_HEIGHT) +
               " m (nodes stand on the floor), found " + formatNumber(o.node_height));
  if (!std::isfinite(o.margin) || o.margin < MIN_MARGIN || o.margin > MAX_MARGIN)
    return bad("margin must be between " + range(MIN_MARGIN, MAX_MARGIN) + " m, found " +
               formatNumber(o.margin));
  if (!std::isfinite(o.storage_depth) || o.storage_depth < MIN_STORAGE_DEPTH ||
      o.storage_depth > MAX_STORAGE_DEPTH)
    return bad("storage_depth must be between " + range(MIN_STORAGE_DEPTH, MAX_STORAGE_DEPTH) +
               " m, found " + formatNumber(o.storage_depth));
  if (!std::isfinite(o.carry_height) || o.carry_height < 0.0 || o.carry_height > MAX_CARRY_HEIGHT)
    return bad("carry_height must be between " + range(0.0, MAX_CARRY_HEIGHT) + " m, found " +
               formatNumber(o.carry_height));
  if (o.obstacles < 0 || o.obstacles > MAX_OBSTACLES)
    return bad("obstacles must be between 0 and " + std::to_string(MAX_OBSTACLES) + ", found " +
               std::to_string(o.obstacles));
  return Outcome::success();
}

/// Lays the slots out in rows from the north edge of the storage strip: node rows first, then
/// beam rows (beams along x). Each row has an aisle north of it where the robot stands to pick
/// (the pick pose lies approach_standoff north of a slot of yaw 0). Returns the strip depth.
/// Storage in columns along y, so that the robot can take a component out and turn with it:
/// a skid-steer base carrying a beam 2 m wide turns only in the open. The columns come in pairs
/// facing each other across a lane; each component lies along y and is picked from the lane
/// side (slot yaw +90 deg: picked from the west; -90 deg: from the east). The lane fits the robot
/// standing at a pick pose, backing out by approach_standoff and turning round with the widest
/// component held ahead; at its north end it opens onto the floor around the structure.
/// Returns the storage depth (y); widens `room_width` when not even one column fits.
double layOutSlots(GoalSpec& goal, double& room_width, double beam_length)
{
  const StructureSpec& st = goal.structure;
  const ManipulatorSpec& m = goal.manipulator;
  const double d = m.approach_standoff;
  const double carry_radius = std::hypot(d + 0.5 * std::max(st.beam_section[0], st.node_size[0]),
                                         0.5 * std::max(beam_length, st.node_size[1]));
  const double turn_radius =
      std::max(carry_radius, std::hypot(0.5 * m.footprint[0], 0.5 * m.footprint[1]));
  const double lane = 2.0 * d + turn_radius + LANE_CLEARANCE;
  // The pick pose of a column's first slot is level with it: the base turns in place there (to
  // face the slot, and back out of the lane), so the slot stands far enough from the south wall
  // for the base to turn with TURN_CLEARANCE to spare (a real base drifts by centimetres).
  double shortest = st.node_size[1] + SLOT_GAP;
  if (!st.beams.empty())
    shortest = std::min(shortest, beam_length + SLOT_GAP);
  const double turn_edge =
      0.5 * std::hypot(m.footprint[0], m.footprint[1]) + TURN_CLEARANCE - 0.5 * shortest;
  const double edge = std::max(STORAGE_EDGE, std::ceil(turn_edge * 100.0 - 1e-9) / 100.0);
  const double half = 0.5 * std::max(st.beam_section[0], st.node_size[0]);
  // Column x positions, east to west: A (picked from the west), then B across the lane
  // (picked from the east), then the next pair back to back with B.
  std::vector<std::pair<double, double>> columns;  // x, slot yaw
  room_width = std::max(room_width, lane + 2.0 * WALL_CLEARANCE + 2.0 * half);
  for (double xa = room_width - WALL_CLEARANCE - half;; xa -= lane + BACK_GAP + 2.0 * half)
  {
    if (xa - 2.0 * d - turn_radius < 0.0)
      break;
    columns.emplace_back(xa, 0.5 * M_PI);
    const double xb = xa - lane;
    if (xb - half < WALL_CLEARANCE)
      break;
    columns.emplace_back(xb, -0.5 * M_PI);
  }
  std::vector<std::pair<std::string, double>> items;  // id, length along the column
  for (const NodeSpec& n : st.nodes)
    items.emplace_back(n.id, st.node_size[1] + SLOT_GAP);
  for (const BeamSpec& b : st.beams)
    items.emplace_back(b.id, beam_length + SLOT_GAP);
  double total = 0.0;
  double longest = 0.0;
  for (const auto& item : items)
  {
    total += item.second;
    longest = std::max(longest, item.second);
  }
  // The shortest column depth that holds everything, filling columns in order.
  const int count = static_cast<int>(columns.size());
  double depth = std::ceil(std::max(longest, total / count) * 10.0 - 1e-9) / 10.0;
  for (;; depth += 0.1)
  {
    int column = 0;
    double used = 0.0;
    for (const auto& item : items)
    {
      if (used + item.second > depth + 1e-9)
      {
        ++column;
        used = 0.0;
      }
      used += item.second;
    }
    if (column < count)
      break;
  }
  auto& slots = goal.environment.storage.slots;
  slots.clear();
  int column = 0;
  double used = 0.0;
  for (const auto& [id, length] : items)
  {
    if (used + length > depth + 1e-9)
    {
      ++column;
      used = 0.0;
    }
    slots.push_back({id,
                     {tidy(columns[column].first), tidy(edge + used + 0.5 * length),
                      tidy(columns[column].second)}});
    used += length;
  }
  return tidy(depth + edge + STORAGE_EDGE);
}

}  // namespace

Outcome makeLatticeGoal(const LatticeOptions& options, GoalSpec& goal)
{
  GoalSpec g;
  const double ns = g.structure.node_size[0];
  const Outcome check = checkOptions(options, ns);
  if (!check.ok())
    return check;
  const int w = options.width;
  const int h = options.height;
  const double s = options.spacing;
  g.name = options.name.empty() ? "lattice_" + std::to_string(w) + "x" + std::to_string(h)
                                : options.name;
  g.source = "<lattice>";

  StructureSpec& st = g.structure;
  auto node_id = [](int i, int j) { return "n" + std::to_string(i) + "_" + std::to_string(j); };
  for (int j = 0; j <= h; ++j)
    for (int i = 0; i <= w; ++i)
      st.nodes.push_back({node_id(i, j), {{tidy(i * s), tidy(j * s), options.node_height}}, 0});
  for (int j = 0; j <= h; ++j)
    for (int i = 0; i < w; ++i)
      st.beams.push_back({"bx" + std::to_string(i) + "_" + std::to_string(j),
                          {{node_id(i, j), node_id(i + 1, j)}},
                          0});
  for (int j = 0; j < h; ++j)
    for (int i = 0; i <= w; ++i)
      st.beams.push_back({"by" + std::to_string(i) + "_" + std::to_string(j),
                          {{node_id(i, j), node_id(i, j + 1)}},
                          0});

  // Room, west to east: margin, structure footprint, margin. South to north: storage strip,
  // margin, structure footprint, margin.
  const double foot_w = w * s + st.node_size[0];
  const double foot_h = h * s + st.node_size[1];
  double room_w = tidy(foot_w + 2.0 * options.margin);
  const double depth = tidy(std::max(options.storage_depth, layOutSlots(g, room_w, s - ns)));
  room_w = tidy(room_w);
  const double room_h = tidy(depth + 2.0 * options.margin + foot_h);
  g.environment.bounds = {{{0.0, 0.0}}, {{room_w, room_h}}};
  g.environment.storage.area = {{{0.0, 0.0}}, {{room_w, depth}}};
  g.placement = {tidy(options.margin + 0.5 * st.node_size[0]),
                 tidy(depth + options.margin + 0.5 * st.node_size[1]), 0.0};
  g.manipulator.start = {tidy(g.placement.x + 0.5 * w * s), tidy(depth + 0.5 * options.margin),
                         0.0};
  g.crane.workspace = g.environment.bounds;
  g.manipulator.carry_height = options.carry_height;

  const Rect foot{{{g.placement.x - 0.5 * st.node_size[0], g.placement.y - 0.5 * st.node_size[1]}},
                  {{g.placement.x - 0.5 * st.node_size[0] + foot_w,
                    g.placement.y - 0.5 * st.node_size[1] + foot_h}}};
  auto grown = [](const Rect& r, double d)
  {
    OrientedBox b = geometry::toBox(r);
    b.half.x += d;
    b.half.y += d;
    return b;
  };
  const OrientedBox keep_out[3] = {grown(foot, STRUCTURE_CLEARANCE),
                                   grown(g.environment.storage.area, STORAGE_CLEARANCE),
                                   {{g.manipulator.start.x, g.manipulator.start.y},
                                    {0.5 * g.manipulator.footprint[0] + START_CLEARANCE,
                                     0.5 * g.manipulator.footprint[1] + START_CLEARANCE},
                                    g.manipulator.start.yaw}};
  std::mt19937 gen(options.seed);
  std::vector<OrientedBox> placed;
  const long long max_tries = static_cast<long long>(TRIES_PER_OBSTACLE) * options.obstacles;
  long long tries = 0;
  while (static_cast<int>(placed.size()) < options.obstacles && tries < max_tries)
  {
    ++tries;
    ObstacleSpec ob;
    ob.size = {{centimetres(uniform(gen, 0.3, 0.8)), centimetres(uniform(gen, 0.3, 0.8))}};
    ob.center = {{centimetres(uniform(gen, 0.0, room_w)), centimetres(uniform(gen, 0.0, room_h))}};
    ob.yaw = centimetres(uniform(gen, 0.0, M_PI));
    ob.height = 1.0;
    const OrientedBox box{
        {ob.center[0], ob.center[1]}, {0.5 * ob.size[0], 0.5 * ob.size[1]}, ob.yaw};
    bool free = geometry::inside(box, g.environment.bounds);
    for (const OrientedBox& k : keep_out)
      free = free && !geometry::overlap(k, box);
    for (const OrientedBox& p : placed)
      free = free && !geometry::overlap(p, box);
    if (!free)
      continue;
    ob.id = "box" + std::to_string(placed.size());
    placed.push_back(box);
    g.environment.obstacles.push_back(ob);
  }
  if (static_cast<int>(placed.size()) < options.obstacles)
    return bad("obstacles: could not place " + std::to_string(options.obstacles) +
               " obstacles in the free floor (placed " + std::to_string(placed.size()) + " in " +
               std::to_string(tries) + " tries); ask for fewer or a larger margin");
  goal = std::move(g);
  return Outcome::success("lattice " + std::to_string(w) + "x" + std::to_string(h) + ": " +
                          std::to_string(goal.structure.nodes.size()) + " nodes, " +
                          std::to_string(goal.structure.beams.size()) + " beams");
}

}  // namespace asm_planner
