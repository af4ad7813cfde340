/// @file assembly_tasks.h
/// The template's composite tasks: SubTask (RetrieveComponent, BraceStructure,
/// RepositionStructure, InstallComponent, and the setup tasks' wrappers), AssembleComponent (one
/// plan step) and AssembleStructure (the whole sequence). TaskTemplate builds them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "asm_executive/recovery_handlers.h"
#include "asm_executive/task.h"
#include "asm_executive/types.h"
#include "asm_executive/world_state.h"

namespace asm_executive
{
class TaskTemplate;

/// The four sub-tasks of a step, in template order.
enum class SubTaskKind
{
  RETRIEVE_COMPONENT = 0,
  BRACE_STRUCTURE = 1,
  REPOSITION_STRUCTURE = 2,
  INSTALL_COMPONENT = 3,
};

/// "RetrieveComponent", "BraceStructure", "RepositionStructure", "InstallComponent".
const char* subTaskName(SubTaskKind kind);
/// Number of sub-tasks of a step.
constexpr int SUBTASK_COUNT = 4;

/// A sequence of behaviour tasks that fills in the sub-task name and the sub-task progress of
/// failures rising through it, and succeeds at once when `already_done` says so at start (e.g.
/// Retrieve while already carrying the component; Brace while already braced).
class SubTask : public SequenceTask
{
 public:
  /// Returns a reason ("already carrying c2") when nothing needs doing, else "".
  using DoneCheck = std::function<std::string()>;

  /// A sub-task `name`, summarised as `params_summary` in snapshots.
  SubTask(std::string name, std::string params_summary, DoneCheck already_done = {});

  std::string summary() const override;
  std::string kind() const override { return "SubTask"; }
  /// Why it was skipped ("" when it ran).
  const std::string& skipped() const { return skipped_; }

 protected:
  void onStart() override;
  NodeStatus onTick() override;
  void onReset() override;
  void annotateFailure(Failure& failure, std::size_t child) const override;

 private:
  std::string params_summary_;
  DoneCheck already_done_;
  std::string skipped_;
};

/// One plan step: RetrieveComponent, BraceStructure, RepositionStructure, InstallComponent.
/// A step that braces its own component (a beam that hangs once installed) runs Retrieve,
/// Install, Brace, Reposition in that order, because the crane can hold only what is part of the
/// structure; other steps run in template order (or with `crane_parallel`, crane tasks beside
/// Retrieve).
/// Stamps the step index, component and carrying flag on failures. As a RepairTarget it rebuilds
/// (with the repaired parameters) every sub-task that has not succeeded, and RetrieveComponent
/// too when the component is no longer carried; sub-tasks that succeeded are not run again.
class AssembleComponent : public TaskGroup, public RepairTarget
{
 public:
  /// Called with the re-parameterised later steps of a repair.
  using FollowingSink = std::function<void(int from_step, const std::vector<StepParams>&)>;

  /// Builds the four sub-tasks from `step` with `tmpl`.
  AssembleComponent(const StepParams& step, int index, TaskTemplate& tmpl, WorldState& world);

  /// The parameters it runs with (the repaired ones after a repair).
  const StepParams& step() const { return step_; }
  int stepIndex() const override { return index_; }
  void applyRepair(const StepParams& step, const std::vector<StepParams>& following) override;
  /// Operator RETRY: rebuilds as after a repair, with the same parameters, and reopens.
  void retryFromFailure();
  /// The step will run again after setup tasks that put its component back in its slot and
  /// release the brace: rebuilds RetrieveComponent and BraceStructure too (each skips itself
  /// when what it does still holds) besides every sub-task that has not succeeded (a
  /// RepositionStructure that succeeded is not done twice), and reopens.
  void restartAfterSetup();
  /// Where the later steps of a repair go (set by AssembleStructure).
  void setFollowingSink(FollowingSink sink) { following_sink_ = std::move(sink); }
  /// How many times it was re-parameterised.
  int repairs() const { return repairs_; }

  std::string summary() const override;
  std::string kind() const override { return "AssembleComponent"; }

 protected:
  void annotateFailure(Failure& failure, std::size_t child) const override;

 private:
  /// Rebuilds every sub-task that has not succeeded, RetrieveComponent when the component is
  /// no longer held, and with `after_setup` RetrieveComponent and BraceStructure in any case.
  void rebuildUnfinished(bool after_setup = false);

  StepParams step_;
  int index_;
  TaskTemplate& template_;
  WorldState& world_;
  FollowingSink following_sink_;
  int repairs_ = 0;
};

/// A stop for the operator in front of a step: its first run raises `failure` (operator_only,
/// so the operator is asked); run again (the operator's RETRY resets it) it succeeds at once.
/// AssembleStructure puts one after the setup tasks that bring the robot to a safe state when
/// no automatic recovery is left (see AssembleStructure::secureBeforeOperator).
class OperatorHold : public Task
{
 public:
  /// A hold that raises `failure`.
  explicit OperatorHold(Failure failure);

  std::string summary() const override;
  std::string kind() const override { return "OperatorHold"; }

 protected:
  NodeStatus onTick() override;
  /// Keeps having raised: the reset of RETRY releases the hold.
  void onReset() override {}

 private:
  Failure failure_;
  bool raised_ = false;
};

/// The whole assembly: setup tasks, then one AssembleComponent per step. As a SequenceTarget it
/// replaces the unfinished part with a re-planned sequence and re-runs a failed child. Children
/// that succeeded stay (the history of what was done).
class AssembleStructure : public SequenceTask, public SequenceTarget
{
 public:
  /// Builds the tree of `plan` with `tmpl`.
  AssembleStructure(const PlanData& plan, TaskTemplate& tmpl);

  /// The failed AssembleComponent's parameters; for a failed OperatorHold, the step it holds.
  const StepParams* failedStep() const override;
  void replaceRemaining(const ReplanAnswer& answer) override;
  void retryFailed() override;
  /// Inserts `setup` and an OperatorHold raising `failure` before the failed step, which stays
  /// FAILED until the operator's RETRY resets the hold: retryFailed() then makes the step run
  /// again (AssembleComponent::restartAfterSetup). A failed setup task (and the setup tasks
  /// and hold after it) is replaced by `setup` and a new hold. False (nothing changed) when the
  /// failed child is a hold or there is none.
  bool secureBeforeOperator(const std::vector<SetupTaskParams>& setup,
                            const Failure& failure) override;

  /// The current plan's steps (replaced by re-plans, updated by repairs).
  std::vector<StepParams> planSteps() const;
  /// Index of the first step of the current plan not yet succeeded (= size when done).
  int nextStep() const;
  /// How many plans it ran (1 + successful re-plans).
  int generation() const { return generation_; }

  std::string summary() const override;
  std::string kind() const override { return "AssembleStructure"; }

 private:
  void appendPlan(const std::vector<SetupTaskParams>& setup, const std::vector<StepParams>& steps);
  void replaceFollowing(int from_step, const std::vector<StepParams>& following);

  TaskTemplate& template_;
  std::vector<AssembleComponent*> current_;  ///< the current plan's AssembleComponents
  int generation_ = 0;
};

}  // namespace asm_executive
