#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geometry2d.h"
#include "goal_internal.h"
#include "goal_structure.h"

namespace asm_planner
{
namespace detail
{
namespace
{
using geometry::EPS;
using geometry::OrientedBox;
using geometry::Vec2;

std::string quote(const std::string& id)
{
  return "'" + id + "'";
}
std::string nodePath(std::size_t i)
{
  return "structure.nodes[" + std::to_string(i) + "]";
}
std::string beamPath(std::size_t i)
{
  return "structure.beams[" + std::to_string(i) + "]";
}
std::string slotPath(std::size_t i)
{
  return "environment.storage.slots[" + std::to_string(i) + "]";
}
std::string obstaclePath(std::size_t i)
{
  return "environment.obstacles[" + std::to_string(i) + "]";
}

/// Ids, references and beam lengths: the checks every later one depends on.
void checkReferences(const GoalSpec& goal, const StructureModel& model, GoalErrorSink& sink)
{
  const StructureSpec& st = goal.structure;
  std::unordered_map<std::string, std::string> owner;  // id -> path of its first use
  for (std::size_t i = 0; i < st.nodes.size(); ++i)
  {
    auto ins = owner.emplace(st.nodes[i].id, nodePath(i));
    if (!ins.second)
      sink.add(nodePath(i) + ".id", "duplicate id " + quote(st.nodes[i].id) + " (already used by " +
                                        ins.first->second + ")");
  }
  for (std::size_t i = 0; i < st.beams.size(); ++i)
  {
    auto ins = owner.emplace(st.beams[i].id, beamPath(i));
    if (!ins.second)
      sink.add(beamPath(i) + ".id", "duplicate id " + quote(st.beams[i].id) + " (already used by " +
                                        ins.first->second + ")");
  }
  std::unordered_map<std::string, std::size_t> pair_owner;
  for (std::size_t i = 0; i < st.beams.size(); ++i)
  {
    const BeamSpec& b = st.beams[i];
    bool ends_ok = true;
    for (std::size_t k = 0; k < 2; ++k)
    {
      if (model.nodeIndex(b.nodes[k]) >= 0)
        continue;
      const std::string path = beamPath(i) + ".nodes[" + std::to_string(k) + "]";
      auto it = owner.find(b.nodes[k]);
      if (it != owner.end())
        sink.add(path, quote(b.nodes[k]) + " is a beam, not a node");
      else
        sink.add(path, "unknown node " + quote(b.nodes[k]));
      ends_ok = false;
    }
    if (!ends_ok)
      continue;
    if (b.nodes[0] == b.nodes[1])
    {
      sink.add(beamPath(i) + ".nodes", "both ends are node " + quote(b.nodes[0]));
      continue;
    }
    const BeamGeometry g = model.beam(b);
    if (g.length <= EPS)
    {
      sink.add(beamPath(i), "zero-length beam: nodes " + quote(b.nodes[0]) + " and " +
                                quote(b.nodes[1]) + " are at the same position");
      continue;
    }
    if (g.free_length <= EPS)
    {
      sink.add(beamPath(i), "zero-length beam: nodes " + quote(b.nodes[0]) + " and " +
                                quote(b.nodes[1]) +
                                " are closer than the node size, leaving no room for a beam");
      continue;
    }
    const std::string key =
        std::min(b.nodes[0], b.nodes[1]) + '\n' + std::max(b.nodes[0], b.nodes[1]);
    auto ins = pair_owner.emplace(key, i);
    if (!ins.second)
      sink.add(beamPath(i) + ".nodes", "beam " + quote(b.id) + " joins the same nodes as beam " +
                                           quote(st.beams[ins.first->second].id) + " (" +
                                           beamPath(ins.first->second) + ")");
  }
}

/// Components that occupy the same space: node/node, beam through node, beam/beam.
void checkOverlaps(const GoalSpec& goal, const StructureModel& model, GoalErrorSink& sink)
{
  const StructureSpec& st = goal.structure;
  const Vec3& ns = st.node_size;
  const double w = st.beam_section[0];
  const double h = st.beam_section[1];
  for (std::size_t i = 0; i < st.nodes.size(); ++i)
  {
    const double z = st.nodes[i].position[2];
    if (z < 0.5 * ns[2] - EPS)
      sink.add(nodePath(i) + ".position",
               "node " + quote(st.nodes[i].id) + " reaches below the floor (z " + formatNumber(z) +
                   " is less than half the node height " + formatNumber(0.5 * ns[2]) + ")");
  }

  std::vector<Rect> iv;
  for (const NodeSpec& n : st.nodes)
    iv.push_back({{{n.position[0] - 0.5 * ns[0], n.position[1] - 0.5 * ns[1]}},
                  {{n.position[0] + 0.5 * ns[0], n.position[1] + 0.5 * ns[1]}}});
  for (const auto& [i, j] : sweepPairs(iv))
  {
    const Vec3& a = st.nodes[i].position;
    const Vec3& b = st.nodes[j].position;
    if (std::fabs(a[0] - b[0]) < ns[0] - EPS && std::fabs(a[1] - b[1]) < ns[1] - EPS &&
        std::fabs(a[2] - b[2]) < ns[2] - EPS)
      sink.add(nodePath(j) + ".position", "node " + quote(st.nodes[j].id) + " overlaps node " +
                                              quote(st.nodes[i].id) + " (" + nodePath(i) +
                                              "): their centres are closer than the node size");
  }

  std::vector<BeamGeometry> beams;
  for (const BeamSpec& b : st.beams)
    beams.push_back(model.beam(b));
  // Nodes in x order, so that each beam only tests the nodes within its x range.
  std::vector<int> by_x(st.nodes.size());
  for (std::size_t i = 0; i < by_x.size(); ++i)
    by_x[i] = static_cast<int>(i);
  std::sort(by_x.begin(), by_x.end(),
            [&](int a, int b) { return st.nodes[a].position[0] < st.nodes[b].position[0]; });
  const Vec3 grown{{0.5 * (ns[0] + w), 0.5 * (ns[1] + w), 0.5 * (ns[2] + h)}};
  for (std::size_t i = 0; i < beams.size(); ++i)
  {
    const BeamGeometry& g = beams[i];
    const double lo = std::min(g.p0[0], g.p1[0]) - grown[0];
    const double hi = std::max(g.p0[0], g.p1[0]) + grown[0];
    auto first = std::lower_bound(by_x.begin(), by_x.end(), lo,
                                  [&](int n, double v) { return st.nodes[n].position[0] < v; });
    std::vector<int> hits;
    for (auto it = first; it != by_x.end() && st.nodes[*it].position[0] <= hi; ++it)
      if (*it != g.a && *it != g.b && segmentThroughBox(g.p0, g.p1, st.nodes[*it].position, grown))
        hits.push_back(*it);
    if (!hits.empty())
    {
      const int n = *std::min_element(hits.begin(), hits.end());
      sink.add(beamPath(i), "beam " + quote(st.beams[i].id) + " passes through node " +
                                quote(st.nodes[n].id) + ", which is not one of its ends");
    }
  }

  iv.clear();
  for (const BeamGeometry& g : beams)
    iv.push_back({{{std::min(g.s0[0], g.s1[0]) - w, std::min(g.s0[1], g.s1[1]) - w}},
                  {{std::max(g.s0[0], g.s1[0]) + w, std::max(g.s0[1], g.s1[1]) + w}}});
  for (const auto& [i, j] : sweepPairs(iv))
  {
    const BeamGeometry& a = beams[i];
    const BeamGeometry& b = beams[j];
    const double a_lo = std::min(a.s0[2], a.s1[2]) - 0.5 * h;
    const double a_hi = std::max(a.s0[2], a.s1[2]) + 0.5 * h;
    const double b_lo = std::min(b.s0[2], b.s1[2]) - 0.5 * h;
    const double b_hi = std::max(b.s0[2], b.s1[2]) + 0.5 * h;
    if (a_lo >= b_hi - EPS || b_lo >= a_hi - EPS)
      continue;
    const double d = geometry::segmentDistance({a.s0[0], a.s0[1]}, {a.s1[0], a.s1[1]},
                                               {b.s0[0], b.s0[1]}, {b.s1[0], b.s1[1]});
    if (d >= w - EPS)
      continue;
    int shared = -1;
    if (a.a == b.a || a.a == b.b)
      shared = a.a;
    else if (a.b == b.a || a.b == b.b)
      shared = a.b;
    if (shared >= 0)
      sink.add(beamPath(j), "beams " + quote(st.beams[j].id) + " and " + quote(st.beams[i].id) +
                                " leave node " + quote(st.nodes[shared].id) +
                                " in the same direction and overlap");
    else if (d <= EPS)
      sink.add(beamPath(j), "beam " + quote(st.beams[j].id) + " crosses beam " +
                                quote(st.beams[i].id) + " (" + beamPath(i) +
                                ") at an overlapping height");
    else
      sink.add(beamPath(j), "beam " + quote(st.beams[j].id) + " overlaps beam " +
                                quote(st.beams[i].id) + " (" + beamPath(i) + "): their axes come " +
                                formatNumber(d) +
                                " m close in the top view, less than the beam width " +
                                formatNumber(w) + " m, at overlapping heights");
  }
}

void checkConnected(const GoalSpec& goal, const StructureModel& model, GoalErrorSink& sink)
{
  const StructureSpec& st = goal.structure;
  std::vector<std::vector<int>> adj(st.nodes.size());
  for (const BeamSpec& b : st.beams)
  {
    const int a = model.nodeIndex(b.nodes[0]);
    const int c = model.nodeIndex(b.nodes[1]);
    adj[a].push_back(c);
    adj[c].push_back(a);
  }
  std::vector<char> seen(st.nodes.size(), 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty())
  {
    const int n = stack.back();
    stack.pop_back();
    for (int m : adj[n])
      if (!seen[m])
      {
        seen[m] = 1;
        stack.push_back(m);
      }
  }
  const std::size_t unreachable = std::count(seen.begin(), seen.end(), 0);
  if (unreachable == 0)
    return;
  const std::size_t first = std::find(seen.begin(), seen.end(), 0) - seen.begin();
  std::string problem = "the structure is not connected: node " + quote(st.nodes[first].id) +
                        " cannot be reached from node " + quote(st.nodes[0].id) + " through beams";
  if (unreachable > 1)
    problem += " (" + std::to_string(unreachable) + " nodes unreachable)";
  sink.add("structure", problem);
}

/// Missing, unknown and duplicate slots; each stored component inside the area, none overlapping.
void checkSlots(const GoalSpec& goal, const StructureModel& model, bool area_ok,
                GoalErrorSink& sink)
{
  const StructureSpec& st = goal.structure;
  const StorageSpec& storage = goal.environment.storage;
  std::unordered_map<std::string, std::size_t> slot_of;
  std::vector<int> known;  // slot indices with a footprint
  std::vector<OrientedBox> boxes(storage.slots.size());
  for (std::size_t i = 0; i < storage.slots.size(); ++i)
  {
    const StorageSlotSpec& s = storage.slots[i];
    if (!model.storedFootprint(s.component, s.pose, boxes[i]))
    {
      sink.add(slotPath(i) + ".component", "unknown component " + quote(s.component));
      continue;
    }
    auto ins = slot_of.emplace(s.component, i);
    if (!ins.second)
    {
      sink.add(slotPath(i) + ".component", "second slot for component " + quote(s.component) +
                                               " (first at " + slotPath(ins.first->second) + ")");
      continue;
    }
    known.push_back(static_cast<int>(i));
  }
  std::vector<std::string> missing;
  for (const NodeSpec& n : st.nodes)
    if (!slot_of.count(n.id))
      missing.push_back(n.id);
  for (const BeamSpec& b : st.beams)
    if (!slot_of.count(b.id))
      missing.push_back(b.id);
  if (missing.size() == 1)
    sink.add("environment.storage.slots", "missing slot for component " + quote(missing[0]));
  else if (!missing.empty())
  {
    std::string list;
    for (std::size_t k = 0; k < std::min<std::size_t>(missing.size(), 5); ++k)
      list += (k ? ", " : "") + quote(missing[k]);
    if (missing.size() > 5)
      list += " and " + std::to_string(missing.size() - 5) + " more";
    sink.add("environment.storage.slots", "missing slots for components " + list);
  }

  if (area_ok)
  {
    for (int i : known)
      if (!geometry::inside(boxes[i], storage.area))
        sink.add(slotPath(i) + ".pose", "component " + quote(storage.slots[i].component) +
                                            " lying here is not inside environment.storage.area");
  }
  std::vector<Rect> iv;
  for (int i : known)
    iv.push_back(geometry::aabb(boxes[i]));
  for (const auto& [a, b] : sweepPairs(iv))
  {
    const int i = known[a];
    const int j = known[b];
    if (geometry::overlap(boxes[i], boxes[j]))
      sink.add(slotPath(j) + ".pose", "component " + quote(storage.slots[j].component) +
                                          " lying here overlaps component " +
                                          quote(storage.slots[i].component) + " in " + slotPath(i));
  }
}

/// First component of `parts` overlapping `box`, or nullptr.
const std::string* firstOverlap(const std::vector<std::pair<std::string, OrientedBox>>& parts,
                                const OrientedBox& box)
{
  for (const auto& p : parts)
    if (geometry::overlap(p.second, box))
      return &p.first;
  return nullptr;
}

}  // namespace

void validateGoal(const GoalSpec& goal, GoalErrorSink& sink)
{
  const StructureModel model(goal);
  bool refs_ok = false;
  if (sink.clean("structure"))
  {
    checkReferences(goal, model, sink);
    refs_ok = sink.clean("structure");
    if (refs_ok)
    {
      checkOverlaps(goal, model, sink);
      checkConnected(goal, model, sink);
    }
  }
  const bool structure_ok = sink.clean("structure");
  const bool bounds_ok = sink.clean("environment.bounds");
  const bool placed_ok = structure_ok && sink.clean("placement");
  std::vector<std::pair<std::string, OrientedBox>> placed;
  if (placed_ok)
    placed = model.placedFootprints();
  const Rect& bounds = goal.environment.bounds;

  if (placed_ok && bounds_ok)
  {
    std::size_t outside = 0;
    const std::string* first = nullptr;
    for (const auto& p : placed)
      if (!geometry::inside(p.second, bounds) && outside++ == 0)
        first = &p.first;
    if (first)
      sink.add("placement",
               "the placed structure leaves environment.bounds: component " + quote(*first) +
                   " is outside" +
                   (outside > 1 ? " (and " + std::to_string(outside - 1) + " more components)"
                                : std::string()));
  }

  const StorageSpec& storage = goal.environment.storage;
  const bool area_ok = sink.clean("environment.storage.area");
  if (area_ok && bounds_ok && !geometry::inside(storage.area, bounds))
    sink.add("environment.storage.area", "lies outside environment.bounds");
  if (area_ok && placed_ok)
  {
    if (const std::string* hit = firstOverlap(placed, geometry::toBox(storage.area)))
      sink.add("environment.storage.area",
               "overlaps component " + quote(*hit) + " of the placed structure");
  }
  const bool slots_ok = refs_ok && sink.clean("environment.storage.slots");
  if (slots_ok)
    checkSlots(goal, model, area_ok, sink);
  // Footprints of the stored components, for the obstacle and start checks.
  std::vector<std::pair<std::string, OrientedBox>> stored;
  if (slots_ok)
  {
    for (const StorageSlotSpec& s : storage.slots)
    {
      OrientedBox box;
      if (model.storedFootprint(s.component, s.pose, box))
        stored.emplace_back(s.component, box);
    }
  }

  const ManipulatorSpec& man = goal.manipulator;
  const bool start_ok = sink.clean("robots.manipulator");
  const OrientedBox robot{
      {man.start.x, man.start.y}, {0.5 * man.footprint[0], 0.5 * man.footprint[1]}, man.start.yaw};

  const auto& obstacles = goal.environment.obstacles;
  if (sink.clean("environment.obstacles"))
  {
    std::unordered_map<std::string, std::size_t> first_of;
    for (std::size_t i = 0; i < obstacles.size(); ++i)
    {
      const ObstacleSpec& ob = obstacles[i];
      auto ins = first_of.emplace(ob.id, i);
      if (!ins.second)
        sink.add(obstaclePath(i) + ".id", "duplicate obstacle id " + quote(ob.id) + " (first at " +
                                              obstaclePath(ins.first->second) + ")");
      const OrientedBox box{
          {ob.center[0], ob.center[1]}, {0.5 * ob.size[0], 0.5 * ob.size[1]}, ob.yaw};
      if (bounds_ok && !geometry::inside(box, bounds))
        sink.add(obstaclePath(i), "lies outside environment.bounds");
      if (const std::string* hit = firstOverlap(placed, box))
        sink.add(obstaclePath(i), "overlaps component " + quote(*hit) + " of the placed structure");
      for (std::size_t k = 0; k < stored.size(); ++k)
      {
        if (!geometry::overlap(stored[k].second, box))
          continue;
        sink.add(obstaclePath(i),
                 "overlaps the storage slot of component " + quote(stored[k].first));
        break;
      }
      if (start_ok && geometry::overlap(robot, box))
        sink.add(obstaclePath(i),
                 "overlaps the robot at its start pose (robots.manipulator.start)");
    }
  }

  if (start_ok)
  {
    if (bounds_ok && !geometry::inside(robot, bounds))
      sink.add("robots.manipulator.start",
               "the robot footprint at the start pose is not inside environment.bounds");
    if (const std::string* hit = firstOverlap(placed, robot))
      sink.add("robots.manipulator.start", "the robot at its start pose overlaps component " +
                                               quote(*hit) + " of the placed structure");
    if (const std::string* hit = firstOverlap(stored, robot))
      sink.add("robots.manipulator.start",
               "the robot at its start pose overlaps the storage slot of component " + quote(*hit));
  }
}

}  // namespace detail
}  // namespace asm_planner
