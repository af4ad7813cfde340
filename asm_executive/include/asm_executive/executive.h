/// @file executive.h
/// The ROS-free executive: owns the world state, the template and the task tree of one
/// assembly. The ROS shell (later) ticks it at a fixed rate, publishes snapshot() and saves
/// progress().
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "asm_executive/assembly_tasks.h"
#include "asm_executive/config.h"
#include "asm_executive/progress.h"
#include "asm_executive/snapshot.h"
#include "asm_executive/task_template.h"

namespace asm_executive
{
/// One assembly at a time.
class Executive
{
 public:
  /// `op` may be nullptr (no level 4). The interfaces and the clock must outlive the executive.
  Executive(ExecutiveConfig config, BehaviourFactory& behaviours, PlannerInterface& planner,
            OperatorInterface* op, const Clock& clock);
  Executive(const Executive&) = delete;
  Executive& operator=(const Executive&) = delete;

  /// Instantiates the tree of `plan`; the world starts with `plan.initial` installed.
  void load(const PlanData& plan);
  /// Restores `progress` and re-plans from its installed set (robot pose, carried and braced
  /// included); on SUCCESS the tree of the answer is instantiated. Returns the planner's code.
  OutcomeCode resume(const Progress& progress, std::string* message = nullptr);
  /// Restores `progress` and runs its saved steps from `next_step` on (no planner call). The
  /// steps are renumbered from 0: the planner client must know the truncated plan.
  void resumeSaved(const Progress& progress);

  /// Advances the tree by one tick (PENDING when nothing is loaded).
  NodeStatus tick();
  /// Halts the tree (preemption): nothing is left RUNNING.
  void halt();
  /// The tree's status (PENDING when nothing is loaded).
  NodeStatus status() const;
  /// The failure the assembly ended with (empty while it has not failed).
  const std::optional<Failure>& failure() const;

  /// `journal` is called before every gripper operation goes out, with world().in_flight set:
  /// the shell saves progress() there (a write-ahead record for a restart; see InFlight).
  void setJournal(std::function<void()> journal) { journal_ = std::move(journal); }

  /// The world state.
  const WorldState& world() const { return world_; }
  /// The world state (the shell may correct it, e.g. from localisation).
  WorldState& world() { return world_; }
  /// The configuration.
  const ExecutiveConfig& config() const { return config_; }
  /// The tree (nullptr before load).
  const AssembleStructure* tree() const { return tree_.get(); }
  /// Flat snapshot of the tree (empty before load).
  std::vector<NodeSnapshot> snapshot() const;
  /// treeSignature() of the tree (empty before load).
  std::vector<uint8_t> signature() const;
  /// Current progress (installed set, plan steps, next step).
  Progress progress() const;

 private:
  ExecutiveConfig config_;
  WorldState world_;
  std::function<void()> journal_;  ///< before template_: the context points to it
  TaskTemplate template_;
  std::unique_ptr<AssembleStructure> tree_;
};

}  // namespace asm_executive
