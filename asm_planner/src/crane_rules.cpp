#include "asm_planner/crane_rules.h"

#include <algorithm>
#include <cmath>

#include "geometry2d.h"

namespace asm_planner
{
namespace
{
int wordsFor(const AssemblyModel& model)
{
  return model.size() > 0 ? (model.size() + 63) / 64 : 1;
}

/// The missing end node of beam b when it hangs in s (exactly one end installed), else -1.
int freeEnd(const AssemblyModel& model, const Word* s, int b)
{
  const Component& beam = model.component(b);
  if (beam.kind != ComponentKind::BEAM || !testBit(s, b))
    return -1;
  const bool a_in = testBit(s, beam.ends[0]);
  const bool b_in = testBit(s, beam.ends[1]);
  if (a_in == b_in)
    return -1;
  return a_in ? beam.ends[1] : beam.ends[0];
}

bool cellClosed(const AssemblyModel& model, const Word* s, int cell)
{
  for (int b : model.cells()[cell].beams)
  {
    const Component& beam = model.component(b);
    if (!testBit(s, b) || !testBit(s, beam.ends[0]) || !testBit(s, beam.ends[1]))
      return false;
  }
  return true;
}

std::vector<Word> withComponent(const AssemblyModel& model, const Word* source, int component)
{
  std::vector<Word> t(wordsFor(model), 0);
  if (source)
    std::copy(source, source + t.size(), t.begin());
  setBit(t.data(), component);
  return t;
}
}  // namespace

CraneStep braceStep(const AssemblyModel& model, const Word* source, int component)
{
  const std::vector<Word> t = withComponent(model, source, component);
  const Component& comp = model.component(component);
  int beam = -1;
  int free_end = -1;
  if (comp.kind == ComponentKind::BEAM)
  {
    free_end = freeEnd(model, t.data(), component);
    beam = free_end >= 0 ? component : -1;
  }
  else if (source)
  {
    for (int b : model.neighbours(component))  // ascending
    {
      if (freeEnd(model, source, b) == component)
      {
        beam = b;
        free_end = component;
        break;
      }
    }
  }
  for (int b = model.nodeCount(); beam < 0 && b < model.size(); ++b)
  {
    free_end = freeEnd(model, t.data(), b);
    beam = free_end >= 0 ? b : -1;
  }
  CraneStep step;
  if (beam < 0)
    return step;
  const Component& bm = model.component(beam);
  const Component& end = model.component(free_end);
  const double dx = end.center[0] - bm.center[0];
  const double dy = end.center[1] - bm.center[1];
  const double n = std::max(std::hypot(dx, dy), 1e-12);
  step.needed = true;
  step.component = beam;
  step.hook = {bm.center[0] + 0.5 * bm.size[0] * dx / n, bm.center[1] + 0.5 * bm.size[0] * dy / n,
               bm.yaw};
  return step;
}

Rect structureBounds(const AssemblyModel& model, const Word* state, int extra)
{
  Rect r;
  bool any = false;
  for (const Component& c : model.components())
  {
    if (c.index != extra && !(state && testBit(state, c.index)))
      continue;
    const geometry::OrientedBox box{
        {c.center[0], c.center[1]}, {0.5 * c.size[0], 0.5 * c.size[1]}, c.yaw};
    for (const geometry::Vec2& p : geometry::corners(box))
    {
      r.min = any ? std::array<double, 2>{{std::min(r.min[0], p.x), std::min(r.min[1], p.y)}}
                  : std::array<double, 2>{{p.x, p.y}};
      r.max = any ? std::array<double, 2>{{std::max(r.max[0], p.x), std::max(r.max[1], p.y)}}
                  : std::array<double, 2>{{p.x, p.y}};
      any = true;
    }
  }
  return r;
}

CraneStep repositionStep(const AssemblyModel& model, const Word* source, int component,
                         double misalignment)
{
  const std::vector<Word> t = withComponent(model, source, component);
  const Component& comp = model.component(component);
  std::vector<int> beams;  // candidate closing beams, ascending
  if (comp.kind == ComponentKind::BEAM)
    beams.push_back(component);
  else
    beams = model.neighbours(component);
  std::vector<Word> empty(wordsFor(model), 0);
  const Word* before = source ? source : empty.data();
  int closing = -1;
  for (int b : beams)
  {
    for (int cell : model.cellsOf(b))
    {
      if (cellClosed(model, t.data(), cell) && !cellClosed(model, before, cell))
      {
        closing = b;
        break;
      }
    }
    if (closing >= 0)
      break;
  }
  CraneStep step;
  if (closing < 0)
    return step;
  const Component& bm = model.component(closing);
  const double shift =
      std::min(misalignment * bm.size[0], std::max(0.0, model.goal().crane.max_reposition));
  const Rect bounds = structureBounds(model, t.data());
  step.needed = true;
  step.component = closing;
  step.hook = {0.5 * (bounds.min[0] + bounds.max[0]), 0.5 * (bounds.min[1] + bounds.max[1]), 0.0};
  step.dx = shift * std::cos(bm.yaw);
  step.dy = shift * std::sin(bm.yaw);
  return step;
}

int bracesStillNeeded(const AssemblyModel& model, const Word* state)
{
  // Braces still to come. A node joins the structure only through a beam hanging from its
  // neighbour, so installing it needs the brace; and that beam, installed while the node was
  // missing, hung too. Every missing node thus costs one brace, plus one more when no installed
  // beam reaches it yet (its beam is still to install, hanging). From the empty structure a
  // sequence needs 2 (nodes - 1) braces whether it starts with a node or a lone beam.
  int missing = 0, unreached = 0, nodes = 0;
  bool empty = true;
  for (const Component& c : model.components())
  {
    const bool installed = testBit(state, c.index);
    empty = empty && !installed;
    if (c.kind != ComponentKind::NODE)
      continue;
    ++nodes;
    if (installed)
      continue;
    ++missing;
    bool reached = false;
    for (int b : model.neighbours(c.index))
      reached = reached || testBit(state, b);
    unreached += reached ? 0 : 1;
  }
  return empty ? std::max(0, 2 * (nodes - 1)) : missing + unreached;
}

}  // namespace asm_planner
