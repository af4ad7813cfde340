#include "asm_planner/assembly_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

namespace asm_planner
{
double distance(const Pose2D& a, const Pose2D& b)
{
  return std::hypot(a.x - b.x, a.y - b.y);
}

AssemblyModel::AssemblyModel(const GoalSpec& goal) : goal_(goal)
{
  const StructureSpec& st = goal.structure;
  const double c = std::cos(goal.placement.yaw);
  const double s = std::sin(goal.placement.yaw);
  auto to_world = [&](const std::array<double, 3>& p)
  {
    return std::array<double, 3>{
        {goal.placement.x + c * p[0] - s * p[1], goal.placement.y + s * p[0] + c * p[1], p[2]}};
  };

  std::unordered_map<std::string, int> node_index;
  for (const NodeSpec& n : st.nodes)
  {
    Component comp;
    comp.index = static_cast<int>(components_.size());
    comp.id = n.id;
    comp.kind = ComponentKind::NODE;
    comp.center = to_world(n.position);
    comp.yaw = goal.placement.yaw;
    comp.size = st.node_size;
    node_index[n.id] = comp.index;
    components_.push_back(comp);
  }
  node_count_ = static_cast<int>(components_.size());
  for (const BeamSpec& b : st.beams)
  {
    Component comp;
    comp.index = static_cast<int>(components_.size());
    comp.id = b.id;
    comp.kind = ComponentKind::BEAM;
    comp.ends = {{node_index.at(b.nodes[0]), node_index.at(b.nodes[1])}};
    const auto& pa = components_[comp.ends[0]].center;
    const auto& pb = components_[comp.ends[1]].center;
    for (int k = 0; k < 3; ++k)
      comp.center[k] = 0.5 * (pa[k] + pb[k]);
    comp.yaw = std::atan2(pb[1] - pa[1], pb[0] - pa[0]);
    const double length =
        std::sqrt((pb[0] - pa[0]) * (pb[0] - pa[0]) + (pb[1] - pa[1]) * (pb[1] - pa[1]) +
                  (pb[2] - pa[2]) * (pb[2] - pa[2]));
    comp.size = {
        {std::max(length - st.node_size[0], 1e-3), st.beam_section[0], st.beam_section[1]}};
    components_.push_back(comp);
  }

  std::unordered_map<std::string, Pose2D> slot_of;
  for (const StorageSlotSpec& slot : goal.environment.storage.slots)
    slot_of[slot.component] = slot.pose;
  approach_count_ = std::max(1, goal.manipulator.approach_positions);
  const double standoff = goal.manipulator.approach_standoff;
  for (Component& comp : components_)
  {
    auto it = slot_of.find(comp.id);
    if (it != slot_of.end())
      comp.storage = it->second;
    const double side = comp.storage.yaw + M_PI / 2;
    comp.pick.x = comp.storage.x + standoff * std::cos(side);
    comp.pick.y = comp.storage.y + standoff * std::sin(side);
    comp.pick.yaw = std::remainder(side + M_PI, 2.0 * M_PI);
    const double phase = comp.kind == ComponentKind::BEAM ? M_PI / 2 : M_PI / 4;
    for (int k = 0; k < approach_count_; ++k)
    {
      const double theta = comp.yaw + phase + 2.0 * M_PI * k / approach_count_;
      Pose2D p;
      p.x = comp.center[0] + standoff * std::cos(theta);
      p.y = comp.center[1] + standoff * std::sin(theta);
      p.yaw = std::remainder(theta + M_PI, 2.0 * M_PI);
      comp.approaches.push_back(p);
    }
  }

  neighbours_.assign(components_.size(), {});
  for (const Component& comp : components_)
  {
    if (comp.kind != ComponentKind::BEAM)
      continue;
    for (int e : comp.ends)
    {
      neighbours_[comp.index].push_back(e);
      neighbours_[e].push_back(comp.index);
    }
  }
  for (auto& n : neighbours_)
  {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  findCells();
}

int AssemblyModel::indexOf(const std::string& id) const
{
  for (const Component& c : components_)
    if (c.id == id)
      return c.index;
  return -1;
}

void AssemblyModel::findCells()
{
  // beam_between[{a, b}] with a < b node indices.
  std::map<std::pair<int, int>, int> beam_between;
  std::vector<std::vector<int>> node_adj(node_count_);
  for (const Component& comp : components_)
  {
    if (comp.kind != ComponentKind::BEAM)
      continue;
    const int a = std::min(comp.ends[0], comp.ends[1]);
    const int b = std::max(comp.ends[0], comp.ends[1]);
    beam_between[{a, b}] = comp.index;
    node_adj[a].push_back(b);
    node_adj[b].push_back(a);
  }
  auto beam = [&](int a, int b)
  {
    auto it = beam_between.find({std::min(a, b), std::max(a, b)});
    return it == beam_between.end() ? -1 : it->second;
  };

  std::set<std::vector<int>> seen;
  auto add_cell = [&](std::vector<int> beams)
  {
    std::sort(beams.begin(), beams.end());
    if (seen.insert(beams).second)
      cells_.push_back(Cell{beams});
  };
  for (int a = 0; a < node_count_; ++a)
  {
    for (std::size_t i = 0; i < node_adj[a].size(); ++i)
    {
      for (std::size_t j = i + 1; j < node_adj[a].size(); ++j)
      {
        const int b = node_adj[a][i];
        const int d = node_adj[a][j];
        if (beam(b, d) >= 0)  // triangle a-b-d
        {
          add_cell({beam(a, b), beam(b, d), beam(a, d)});
          continue;
        }
        for (int c : node_adj[b])
        {
          if (c == a || c == d || beam(c, d) < 0 || beam(a, c) >= 0)
            continue;
          add_cell({beam(a, b), beam(b, c), beam(c, d), beam(d, a)});
        }
      }
    }
  }
  cells_of_.assign(components_.size(), {});
  for (std::size_t k = 0; k < cells_.size(); ++k)
    for (int b : cells_[k].beams)
      cells_of_[b].push_back(static_cast<int>(k));
}

}  // namespace asm_planner
