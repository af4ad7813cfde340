/// @file task_template.h
/// The structure-assembly task template (the paper's Fig. 4): instantiates and parameterises the
/// task tree of a plan and attaches the recovery handlers of each level.
///
///   AssembleStructure                      [Replan, Operator]  (operator_mode: [Operator])
///     ReturnComponent / ReleaseBrace       setup tasks (behaviours)      [Escalate, Retry]
///     AssembleComponent (one per step)     [Repair]  (operator_mode: none)
///       RetrieveComponent:   Goto(retrieve_path) Align(retrieve_markers) Manipulate(grasp)
///       BraceStructure:      Brace(brace)            (no children when not needed)
///       RepositionStructure: Reposition(reposition)  (no children when not needed)
///       InstallComponent:    Goto(install_path) Align(install_markers)
///                            [Redock: Goto(end of install_path) Align, when the base is off it]
///                            Manipulate(install_pose, connections)
///   every behaviour task:                  [Escalate(operator_only), Retry(limits of its kind)]
#pragma once

#include <functional>
#include <memory>
#include <set>
#include <vector>

#include "asm_executive/assembly_tasks.h"
#include "asm_executive/behaviour.h"
#include "asm_executive/clock.h"
#include "asm_executive/config.h"
#include "asm_executive/operator_interface.h"
#include "asm_executive/planner_interface.h"
#include "asm_executive/world_state.h"

namespace asm_executive
{
/// What the template's tasks run against. The referenced objects outlive the tree.
struct ExecutiveContext
{
  const ExecutiveConfig* config = nullptr;
  BehaviourFactory* behaviours = nullptr;
  PlannerInterface* planner = nullptr;
  OperatorInterface* op =
      nullptr;  ///< nullptr: no level 4 (unrecovered failures fail the assembly)
  WorldState* world = nullptr;
  const Clock* clock = nullptr;
  /// Called before a gripper operation starts, with world->in_flight set (may be nullptr).
  const std::function<void()>* journal = nullptr;
};

/// Builds task trees from plans. Tasks keep a reference to it (to rebuild after repairs and
/// re-plans), so it must outlive the trees it builds.
class TaskTemplate
{
 public:
  /// Every pointer of `context` except `op` must be set.
  explicit TaskTemplate(const ExecutiveContext& context);

  /// The whole tree of `plan`, with the structure-level handlers attached.
  std::unique_ptr<AssembleStructure> instantiate(const PlanData& plan);
  /// One AssembleComponent for step `index`, with its repair handler.
  std::unique_ptr<AssembleComponent> buildStep(const StepParams& step, int index);
  /// One sub-task of a step.
  std::unique_ptr<Task> buildSubTask(const StepParams& step, int index, SubTaskKind kind);
  /// One setup task: ReleaseBrace; ReturnComponent, with dock_align a sub-task (the drive as
  /// addDrive, its run-in Align optional, then the put-back from the end of the path).
  std::unique_ptr<Task> buildSetupTask(const SetupTaskParams& setup);
  /// Adds a drive to `task`: one Goto, or with ExecutiveConfig::dock_align (three or more
  /// waypoints and markers to see) Goto to the run-in point, Align on `markers` (with
  /// lookAgain), Goto to the end; with ExecutiveConfig::pre_align_distance and align_interval
  /// also optional Aligns on the way (a drive without a load gets waypoints for them on its long
  /// straight segments). With `put_back` (ReturnComponent) the
  /// Align at the run-in point is optional too (the slot's neighbours may be gone) and the last
  /// segment is left to the put-back. True when it docked.
  bool addDrive(SubTask& task, const BehaviourParams& go, const std::vector<int>& markers,
                bool put_back = false);
  /// The Align at the end of a drive `path` (before the grasp or the install): after a docked
  /// drive (`docked`) an optional Align, since the run-in point's Align localised the base;
  /// else addAlign with lookAgain from look_back_distance straight behind the end pose.
  void addFinalAlign(SubTask& task, const BehaviourParams& base, const std::vector<int>& markers,
                     bool docked, const std::vector<Pose2D>& path);
  /// Adds an Align on `markers` to `task` (the other parameters from `base`; carrying, with the
  /// pickUpAgain fallback). `look_again` (if any) runs before each retry after
  /// MARKERS_NOT_VISIBLE, instead of the relocalising Align.
  void addAlign(SubTask& task, const BehaviourParams& base, const std::vector<int>& markers,
                std::unique_ptr<Task> look_again = nullptr);
  /// One Goto of a drive; carrying, with the pickUpAgain fallback.
  std::unique_ptr<Task> buildDrive(const BehaviourParams& go);
  /// An Align that counts as done when the markers are not in view (no retries); carrying,
  /// with the pickUpAgain fallback.
  std::unique_ptr<Task> buildOptionalAlign(const BehaviourParams& params);
  /// One behaviour task with its contingency handlers (`first`, if any, before the retries; a
  /// Goto's retries with ExecutiveConfig::relocalise_on_retry Align on landmarks() first; an
  /// Align's retries after MARKERS_NOT_VISIBLE run `blind_prepare` first when given, else
  /// that relocalising Align).
  std::unique_ptr<BehaviourTask> buildBehaviour(const BehaviourParams& params,
                                                BehaviourTask::Effect on_success = {},
                                                std::unique_ptr<FailureHandler> first = nullptr,
                                                std::unique_ptr<Task> blind_prepare = nullptr);

  /// The context.
  const ExecutiveContext& context() const { return context_; }
  /// The marker ids of every step instantiated or built so far (their retrieve and install
  /// sets), sorted: what an Align may localise on wherever the base stands.
  std::vector<int> landmarks() const { return {landmarks_.begin(), landmarks_.end()}; }

 private:
  void addLandmarks(const StepParams& step);
  /// Builds the behaviour again for a pick-up: with `fallback` (the next pick-up) when not null.
  using Rebuild = std::function<std::unique_ptr<Task>(std::unique_ptr<FailureHandler> fallback)>;
  /// For a behaviour that carries (`params.carrying`, a component): a level-1 fallback for
  /// DROPPED that grasps the component where it fell (with the grasp's retries), then runs
  /// `then` (the behaviour again, itself with this fallback until
  /// ExecutiveConfig::pickup_attempts pick-ups were made: `attempt` counts them). A grasp there
  /// that fails after its retries is a DROPPED for the operator. nullptr for a behaviour that
  /// does not carry.
  std::unique_ptr<FailureHandler> pickUpAgain(const BehaviourParams& params, const Rebuild& then,
                                              int attempt = 1);
  /// With ExecutiveConfig::redock_distance: drive back to the end of `path` (then an optional
  /// Align on `markers`) when the pose the last Align corrected is further from it than that
  /// (or than redock_yaw), before the grasp or the install; skipped when close enough, and
  /// optional (a drive there that fails leaves the base where it is, as without it).
  void addRedock(SubTask& task, const BehaviourParams& base, const std::vector<int>& markers,
                 const std::vector<Pose2D>& path);
  /// `markers` and landmarks(), sorted, without repeats.
  std::vector<int> withLandmarks(const std::vector<int>& markers) const;
  /// With ExecutiveConfig::look_back_distance: Goto `back`, an optional Align on withLandmarks
  /// (`markers`), Goto `here` (the run-in Align's prepare: a base too close to its markers, or
  /// beside them, sees them from further back); nullptr when off.
  std::unique_ptr<Task> lookAgain(const BehaviourParams& base, const Pose2D& back,
                                  const Pose2D& here, const std::vector<int>& markers);
  /// ExecutiveConfig::look_around: the optional Align `look`, then while none has seen a
  /// marker: turn in place a quarter left, a quarter right, about (from the heading at the
  /// start; a turn that fails is skipped), each followed by `look`.
  std::unique_ptr<Task> lookAround(const BehaviourParams& look);
  /// buildOptionalAlign without the fallback; `on_seen` runs when the Align saw its markers.
  std::unique_ptr<BehaviourTask> optionalAlign(const BehaviourParams& params,
                                               BehaviourTask::Effect on_seen = {});
  /// The behaviour task alone, with only the escalation of ExecutiveConfig::operator_only (every
  /// behaviour task has it; buildBehaviour adds the retries, buildOptionalAlign its ignore).
  std::unique_ptr<BehaviourTask> behaviourTask(const BehaviourParams& params,
                                               BehaviourTask::Effect on_success = {});

  ExecutiveContext context_;
  std::set<int> landmarks_;
};

}  // namespace asm_executive
