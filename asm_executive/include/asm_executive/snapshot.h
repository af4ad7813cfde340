/// @file snapshot.h
/// A flat, serialisable view of the task tree (for the later `~task_tree` topic and show_tree).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "asm_executive/task.h"

namespace asm_executive
{
/// One node of the tree, in depth-first pre-order.
struct NodeSnapshot
{
  int index = 0;     ///< position in the list
  int parent = -1;   ///< index of the parent (-1: root)
  int depth = 0;     ///< 0 for the root
  std::string name;  ///< "AssembleComponent", "Goto", ...
  std::string kind;  ///< "AssembleStructure", "SubTask", "Behaviour", "Sequence", ...
  NodeStatus status = NodeStatus::PENDING;
  std::string params;                   ///< parameter summary
  std::vector<std::string> handlers;    ///< handler summaries, in order
  bool waiting = false;                 ///< a handler of this node is waiting
  std::string recovery_of;              ///< set when the node is a handler's recovery subtree
  std::optional<Failure> last_failure;  ///< the latest failure that reached the node
};

/// The tree under `root`, depth-first, including handlers' recovery subtrees.
std::vector<NodeSnapshot> snapshotTree(const Task& root);
/// Each node's status and waiting flag, in snapshotTree()'s order, with no text: when it is
/// unchanged, so is the snapshot but for handler counters and failures, which change only
/// with a status. Cheap enough for every tick; a snapshot of a large tree is not.
std::vector<uint8_t> treeSignature(const Task& root);
/// Indented text, one node a line: "  InstallComponent [RUNNING] ... | last failure: ...".
std::string snapshotToText(const std::vector<NodeSnapshot>& nodes);
/// Number of nodes with `status`.
int countStatus(const std::vector<NodeSnapshot>& nodes, NodeStatus status);

}  // namespace asm_executive
