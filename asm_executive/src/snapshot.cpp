/// @file snapshot.cpp
/// Flattening the task tree for display and publication.
#include <sstream>

#include "asm_executive/snapshot.h"

namespace asm_executive
{
namespace
{
void visit(const Task& task, int parent, int depth, const std::string& recovery_of,
           std::vector<NodeSnapshot>& out)
{
  NodeSnapshot n;
  n.index = static_cast<int>(out.size());
  n.parent = parent;
  n.depth = depth;
  n.name = task.name();
  n.kind = task.kind();
  n.status = task.status();
  n.params = task.summary();
  n.waiting = task.handlerWaiting();
  n.recovery_of = recovery_of;
  n.last_failure = task.lastFailure();
  for (const auto& h : task.handlers())
    n.handlers.push_back(h->summary());
  out.push_back(n);
  const int self = n.index;
  for (std::size_t i = 0; i < task.childCount(); ++i)
    visit(task.child(i), self, depth + 1, {}, out);
  for (const auto& h : task.handlers())
    if (const Task* r = h->recoveryTask())
      visit(*r, self, depth + 1, h->name(), out);
}
void sign(const Task& task, std::vector<uint8_t>& out)
{
  out.push_back(static_cast<uint8_t>(static_cast<int>(task.status()) * 2 + task.handlerWaiting()));
  for (std::size_t i = 0; i < task.childCount(); ++i)
    sign(task.child(i), out);
  for (const auto& h : task.handlers())
    if (const Task* r = h->recoveryTask())
    {
      out.push_back(0xff);  // a recovery subtree begins
      sign(*r, out);
    }
}
}  // namespace

std::vector<uint8_t> treeSignature(const Task& root)
{
  std::vector<uint8_t> out;
  sign(root, out);
  return out;
}

std::vector<NodeSnapshot> snapshotTree(const Task& root)
{
  std::vector<NodeSnapshot> out;
  visit(root, -1, 0, {}, out);
  return out;
}

std::string snapshotToText(const std::vector<NodeSnapshot>& nodes)
{
  std::ostringstream s;
  for (const NodeSnapshot& n : nodes)
  {
    s << std::string(static_cast<std::size_t>(n.depth) * 2, ' ') << n.name << " ["
      << nodeStatusName(n.status) << (n.waiting ? ", waiting" : "") << "]";
    if (!n.recovery_of.empty())
      s << " (recovery of " << n.recovery_of << ")";
    if (!n.params.empty())
      s << " " << n.params;
    for (const std::string& h : n.handlers)
      s << " " << h;
    if (n.last_failure)
      s << " | last failure: " << n.last_failure->describe();
    s << "\n";
  }
  return s.str();
}

int countStatus(const std::vector<NodeSnapshot>& nodes, NodeStatus status)
{
  int count = 0;
  for (const NodeSnapshot& n : nodes)
    if (n.status == status)
      ++count;
  return count;
}

}  // namespace asm_executive
