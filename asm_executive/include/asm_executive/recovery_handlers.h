/// @file recovery_handlers.h
/// The planner and operator levels of recovery as failure handlers: RepairHandler (level 2, on
/// AssembleComponent), ReplanHandler (level 3) and OperatorHandler (level 4, both on
/// AssembleStructure). They act on their owner through the small target interfaces below.
#pragma once

#include <string>
#include <vector>

#include "asm_executive/operator_interface.h"
#include "asm_executive/planner_interface.h"
#include "asm_executive/task.h"
#include "asm_executive/world_state.h"

namespace asm_executive
{
/// What RepairHandler needs of the step it protects (AssembleComponent).
class RepairTarget
{
 public:
  virtual ~RepairTarget() = default;
  /// Index of the step in the current plan.
  virtual int stepIndex() const = 0;
  /// Re-parameterises the failed step and prepares it to continue from the failed sub-task;
  /// `following` (when not empty) re-parameterises the later steps.
  virtual void applyRepair(const StepParams& step, const std::vector<StepParams>& following) = 0;
};

/// What ReplanHandler and OperatorHandler need of the sequence they protect (AssembleStructure).
class SequenceTarget
{
 public:
  virtual ~SequenceTarget() = default;
  /// The step whose AssembleComponent failed, or nullptr (a setup task failed).
  virtual const StepParams* failedStep() const = 0;
  /// Replaces everything not yet succeeded by the answer's setup tasks and steps.
  virtual void replaceRemaining(const ReplanAnswer& answer) = 0;
  /// Prepares the failed child to run again from where it failed.
  virtual void retryFailed() = 0;
  /// Before the operator is asked about the failed step: runs `setup` (ReturnComponent,
  /// ReleaseBrace) first, then stops with `failure` for the operator; RETRY then runs the step
  /// again; a failed setup task is replaced by `setup` (planned again from where the robot
  /// stopped). False when nothing changed.
  virtual bool secureBeforeOperator(const std::vector<SetupTaskParams>& setup,
                                    const Failure& failure) = 0;
};

/// The re-plan query for the current world state. With `failed` the step's edge is impassable
/// (every approach: repair already found none); with `failure` its obstacle is reported.
ReplanQuery makeReplanQuery(const WorldState& world, const StepParams* failed,
                            const Failure* failure);

/// Level 2: asks the planner for another parameterisation of the failed step; on SUCCESS the
/// step is re-parameterised and continues from the failed sub-task. Anything else (NO_REPAIR,
/// planner errors, more than `max_repairs` attempts, operator_only failures) passes the failure
/// on with a history entry.
class RepairHandler : public FailureHandler
{
 public:
  /// Repairs `target` through `planner`, at most `max_repairs` times.
  RepairHandler(RepairTarget& target, PlannerInterface& planner, WorldState& world,
                int max_repairs);

  Reaction handle(Task& owner, const Failure& failure) override;
  std::string summary() const override;

  /// Repair requests made.
  int attempts() const { return attempts_; }
  /// The last answer's code.
  OutcomeCode lastCode() const { return last_code_; }

 private:
  RepairTarget& target_;
  PlannerInterface& planner_;
  WorldState& world_;
  int max_repairs_;
  int attempts_ = 0;
  OutcomeCode last_code_ = OutcomeCode::SUCCESS;
};

/// Level 3: marks the failed edge impassable and asks the planner for a new sequence from the
/// current state; on SUCCESS the rest of the tree is replaced by the setup tasks and new steps.
/// Passes the failure on otherwise (and after `max_replans` attempts, or operator_only).
class ReplanHandler : public FailureHandler
{
 public:
  /// Re-plans `target` through `planner`, at most `max_replans` times.
  ReplanHandler(SequenceTarget& target, PlannerInterface& planner, WorldState& world,
                int max_replans);

  Reaction handle(Task& owner, const Failure& failure) override;
  std::string summary() const override;

  /// Re-plan requests made.
  int attempts() const { return attempts_; }

 private:
  /// Passes `f` on to the operator, after `safe_setup` (when the robot holds a component or
  /// the crane braces) has put the component back and released the brace.
  Reaction passSafely(Failure f, const std::vector<SetupTaskParams>& safe_setup);
  /// Passes `f` on with the component still held: the last safe states' setup tasks failed.
  Reaction passUnsafe(Failure f);
  /// True when a setup task failed (no step did) and the safe state was planned again
  /// MAX_SAFE_RETRIES times in a row already.
  bool safeStatesSpent() const;

  SequenceTarget& target_;
  PlannerInterface& planner_;
  WorldState& world_;
  int max_replans_;
  int attempts_ = 0;
  /// Safe states planned again in a row because the last one's setup task failed.
  int safe_retries_ = 0;
  OutcomeCode last_code_ = OutcomeCode::SUCCESS;
};

/// Level 4: asks the operator and waits. RETRY re-runs the failed step from where it failed;
/// DONE_BY_HAND sets the installed set (and carried / braced) from the decision and re-plans
/// from it (asking again if that fails); ABORT passes an ABORTED failure on, failing the owner.
class OperatorHandler : public FailureHandler
{
 public:
  /// Asks `op` about failures of `target`; re-plans with `planner` after DONE_BY_HAND.
  OperatorHandler(SequenceTarget& target, OperatorInterface& op, PlannerInterface& planner,
                  WorldState& world);

  Reaction handle(Task& owner, const Failure& failure) override;
  Reaction poll(Task& owner) override;
  void halt(Task& owner) override;
  std::string summary() const override;

  /// Requests made.
  int requests() const { return requests_; }

 private:
  Reaction ask(const std::string& reason);

  SequenceTarget& target_;
  OperatorInterface& op_;
  PlannerInterface& planner_;
  WorldState& world_;
  Failure failure_;
  int requests_ = 0;
  bool waiting_ = false;
  std::string last_decision_;
};

}  // namespace asm_executive
