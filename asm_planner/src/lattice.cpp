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
constexpr double MIN_MARGIN = 1.0;  // the robot (0.8 m wide) must fit between storage and structure
constexpr double MAX_MARGIN = 50.0;
constexpr double MIN_STORAGE_DEPTH = 0.5;
constexpr double MAX_STORAGE_DEPTH = 50.0;
constexpr int MAX_OBSTACLES = 200;
constexpr double SLOT_GAP = 0.3;             // free floor between stored components in a row
constexpr double AISLE_CLEARANCE = 0.6;      // between a picking robot's back and the next row
constexpr double WALL_CLEARANCE = 0.3;       // between a picking robot's side and a wall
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
  if (o.obstacles < 0 || o.obstacles > MAX_OBSTACLES)
    return bad("obstacles must be between 0 and " + std::to_string(MAX_OBSTACLES) + ", found " +
               std::to_string(o.obstacles));
  return Outcome::success();
}

/// Lays the slots out in rows from the north edge of the storage strip: node rows first, then
/// beam rows (beams along x). Each row has an aisle north of it where the robot stands to pick
/// (the pick pose lies approach_standoff north of a slot of yaw 0). Returns the strip depth.
double layOutSlots(GoalSpec& goal, double room_width, double beam_length)
{
  const StructureSpec& st = goal.structure;
  const double row_pitch =
      goal.manipulator.approach_standoff + 0.5 * goal.manipulator.footprint[0] + AISLE_CLEARANCE;
  const double node_pitch = st.node_size[0] + SLOT_GAP;
  const double beam_pitch = beam_length + SLOT_GAP;
  // Keep the picking robot (its width across the aisle) off the side walls.
  const double side = 0.5 * goal.manipulator.footprint[1] + WALL_CLEARANCE;
  const double usable = std::max(room_width - 2.0 * side, beam_pitch);
  const int nodes_per_row = std::max(1, static_cast<int>(std::floor(usable / node_pitch)));
  const int beams_per_row = std::max(1, static_cast<int>(std::floor(usable / beam_pitch)));
  const int node_rows = (static_cast<int>(st.nodes.size()) + nodes_per_row - 1) / nodes_per_row;
  const int beam_rows = (static_cast<int>(st.beams.size()) + beams_per_row - 1) / beams_per_row;
  auto& slots = goal.environment.storage.slots;
  slots.clear();
  // Row centres are measured down from the strip's north edge (y = depth), set once known.
  for (std::size_t k = 0; k < st.nodes.size(); ++k)
  {
    const int row = static_cast<int>(k) / nodes_per_row;
    const int col = static_cast<int>(k) % nodes_per_row;
    slots.push_back(
        {st.nodes[k].id, {tidy(side + node_pitch * (col + 0.5)), -row_pitch * (row + 0.5), 0.0}});
  }
  for (std::size_t k = 0; k < st.beams.size(); ++k)
  {
    const int row = node_rows + static_cast<int>(k) / beams_per_row;
    const int col = static_cast<int>(k) % beams_per_row;
    slots.push_back(
        {st.beams[k].id, {tidy(side + beam_pitch * (col + 0.5)), -row_pitch * (row + 0.5), 0.0}});
  }
  return row_pitch * (node_rows + beam_rows);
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
  const double room_w = tidy(foot_w + 2.0 * options.margin);
  const double depth = tidy(std::max(options.storage_depth, layOutSlots(g, room_w, s - ns)));
  for (StorageSlotSpec& slot : g.environment.storage.slots)
    slot.pose.y = tidy(slot.pose.y + depth);
  const double room_h = tidy(depth + 2.0 * options.margin + foot_h);
  g.environment.bounds = {{{0.0, 0.0}}, {{room_w, room_h}}};
  g.environment.storage.area = {{{0.0, 0.0}}, {{room_w, depth}}};
  g.placement = {tidy(options.margin + 0.5 * st.node_size[0]),
                 tidy(depth + options.margin + 0.5 * st.node_size[1]), 0.0};
  g.manipulator.start = {tidy(g.placement.x + 0.5 * w * s), tidy(depth + 0.5 * options.margin),
                         0.0};
  g.crane.workspace = g.environment.bounds;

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
