/// @file task.h
/// The task tree: stateful, tick-based nodes (BehaviorTree.CPP) with TDL-style failure handling.
/// A node that fails hands its Failure to its own handlers, in order; a handler either passes it
/// on (possibly annotated) or reacts (retry, resume, wait, succeed). A failure no handler takes
/// fails the node, and its parent's handlers see it next: failures rise to the nearest ancestor
/// with a handler that takes them.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "asm_executive/failure.h"

namespace asm_executive
{
/// State of a task node.
enum class NodeStatus
{
  PENDING,  ///< never started (or reset)
  RUNNING,  ///< started and not finished (or a handler is working on its failure)
  SUCCEEDED,
  FAILED,  ///< ended with a failure no handler recovered from
  HALTED,  ///< stopped from above before it ended
};

/// "PENDING", "RUNNING", ...
const char* nodeStatusName(NodeStatus status);
/// SUCCEEDED, FAILED or HALTED.
inline bool isTerminal(NodeStatus s)
{
  return s == NodeStatus::SUCCEEDED || s == NodeStatus::FAILED || s == NodeStatus::HALTED;
}

class Task;

/// What a handler does with a failure.
struct Reaction
{
  /// The reaction kinds.
  enum class Kind
  {
    PASS,     ///< not handled: `failure` goes to the next handler, then to the parent
    RETRY,    ///< restart the owner from scratch (children reset; handler counters kept)
    RESUME,   ///< the handler repaired the owner's subtree: continue running it
    WAIT,     ///< the handler is busy (operator, fallback, delay): poll it on the next ticks
    SUCCEED,  ///< the owner counts as succeeded
  };
  Kind kind = Kind::PASS;
  Failure failure;  ///< PASS: the failure handed on

  /// PASS `f` on.
  static Reaction pass(Failure f) { return Reaction{Kind::PASS, std::move(f)}; }
  /// RETRY the owner.
  static Reaction retry() { return Reaction{Kind::RETRY, {}}; }
  /// RESUME the owner.
  static Reaction resume() { return Reaction{Kind::RESUME, {}}; }
  /// WAIT: poll again next tick.
  static Reaction wait() { return Reaction{Kind::WAIT, {}}; }
  /// SUCCEED the owner.
  static Reaction succeed() { return Reaction{Kind::SUCCEED, {}}; }
};

/// A failure handler attached to a task. Handlers are small objects composed per node; the
/// template decides which node gets which (retry at behaviours, repair at AssembleComponent,
/// re-plan and operator at AssembleStructure).
class FailureHandler
{
 public:
  /// A handler called `name`.
  explicit FailureHandler(std::string name) : name_(std::move(name)) {}
  virtual ~FailureHandler() = default;

  /// The handler's name (shown in the tree snapshot).
  const std::string& name() const { return name_; }
  /// Name and state, e.g. "Retry{BLOCKED 1/2}".
  virtual std::string summary() const { return name_; }
  /// The owner failed with `failure` (nothing below the owner is RUNNING any more).
  virtual Reaction handle(Task& owner, const Failure& failure) = 0;
  /// Called each tick while the handler's last reaction was WAIT.
  virtual Reaction poll(Task& owner);
  /// The owner is halted while the handler waits: stop what it is doing.
  virtual void halt(Task& /*owner*/) {}
  /// The owner is reset from above: forget counters.
  virtual void reset() {}
  /// A subtree the handler runs while it waits (snapshot only), or nullptr.
  virtual const Task* recoveryTask() const { return nullptr; }

 private:
  std::string name_;
};

/// A node of the task tree. tick() advances it; halt() stops it and its subtree; reset() makes
/// it PENDING again. Subclasses implement onTick() and call fail() to raise a failure.
/// Invariant: when a task is FAILED, HALTED or SUCCEEDED, no task below it is RUNNING.
class Task
{
 public:
  /// A PENDING task called `name`.
  explicit Task(std::string name) : name_(std::move(name)) {}
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  /// Advances the task by one tick and returns its status. Terminal states stay.
  NodeStatus tick();
  /// Stops a RUNNING task and everything below it: running descendants end HALTED, a waiting
  /// handler is halted. No effect on PENDING or finished tasks.
  void halt();
  /// Halts if running, then makes the task and its subtree PENDING (handlers forget counters).
  void reset();
  /// Makes a FAILED or HALTED task RUNNING again without restarting it: its children stay as
  /// they are (a handler above repaired them). Used by resume-style recoveries.
  void reopen();

  /// The task's name ("Goto", "InstallComponent", ...).
  const std::string& name() const { return name_; }
  /// Its current state.
  NodeStatus status() const { return status_; }
  /// The failure it ended with (set while FAILED).
  const std::optional<Failure>& failure() const { return failure_; }
  /// The latest failure that reached it, handled or not.
  const std::optional<Failure>& lastFailure() const { return last_failure_; }
  /// Parameter summary for the snapshot.
  virtual std::string summary() const { return {}; }
  /// Node type for the snapshot ("Sequence", "Behaviour", ...).
  virtual std::string kind() const { return "Task"; }
  /// True while one of its handlers waits (operator, fallback, retry delay).
  bool handlerWaiting() const { return waiting_handler_ >= 0; }

  /// Number of children.
  std::size_t childCount() const { return children_.size(); }
  /// Child `i`.
  Task& child(std::size_t i) { return *children_.at(i); }
  /// Child `i`.
  const Task& child(std::size_t i) const { return *children_.at(i); }
  /// The parent, or nullptr for a root.
  Task* parent() const { return parent_; }
  /// Appends a child (spawning a subtask) and returns it.
  Task& addChild(std::unique_ptr<Task> child);
  /// Attaches a handler after the existing ones and returns it.
  FailureHandler& addHandler(std::unique_ptr<FailureHandler> handler);
  /// The handlers, in the order they see failures.
  const std::vector<std::unique_ptr<FailureHandler>>& handlers() const { return handlers_; }

 protected:
  /// Called on the first tick after PENDING and after a RETRY.
  virtual void onStart() {}
  /// One tick of work: RUNNING, SUCCEEDED, or `return fail(...)`.
  virtual NodeStatus onTick() = 0;
  /// Stop work in progress. Default: halt every child.
  virtual void onHalt();
  /// Forget progress. Default: reset every child.
  virtual void onReset();
  /// Raises `failure`: return its result from onTick().
  NodeStatus fail(Failure failure);

  /// Replaces child `i` (the old one is halted and destroyed).
  void replaceChild(std::size_t i, std::unique_ptr<Task> child);
  /// Inserts `child` before child `i` (at the end when `i` >= childCount()) and returns it.
  Task& insertChild(std::size_t i, std::unique_ptr<Task> child);
  /// Removes the children from index `first` on (halting them).
  void eraseChildrenFrom(std::size_t first);
  /// Removes child `i` (halting it).
  void eraseChild(std::size_t i);

  std::vector<std::unique_ptr<Task>> children_;

 private:
  NodeStatus dispatch(Failure failure, std::size_t first_handler);
  NodeStatus react(Reaction reaction, std::size_t handler);

  std::string name_;
  Task* parent_ = nullptr;
  NodeStatus status_ = NodeStatus::PENDING;
  bool started_ = false;
  int waiting_handler_ = -1;
  std::optional<Failure> raised_;
  std::optional<Failure> failure_;
  std::optional<Failure> last_failure_;
  std::vector<std::unique_ptr<FailureHandler>> handlers_;
};

/// Runs its children in order (SEQUENCE) or concurrently under serial constraints (PARALLEL,
/// TDL's "serial" between siblings). Succeeds when every child succeeded; when a child fails it
/// halts the running siblings and raises the child's failure (annotated by annotateFailure()).
/// It keeps no state of its own beyond its children's: a handler that replaces or reopens a
/// failed child makes it continue from there. HALTED children are reset and run again.
class TaskGroup : public Task
{
 public:
  /// How the children run.
  enum class Mode
  {
    SEQUENCE,
    PARALLEL,
  };
  /// An empty group (it succeeds at once until children are added).
  TaskGroup(std::string name, Mode mode) : Task(std::move(name)), mode_(mode) {}

  /// PARALLEL: child `after` starts only once child `before` succeeded.
  void addSerialConstraint(std::size_t before, std::size_t after);
  /// The mode.
  Mode mode() const { return mode_; }
  std::string kind() const override { return mode_ == Mode::SEQUENCE ? "Sequence" : "Parallel"; }
  /// Index of the first FAILED child, or -1.
  int failedChild() const;

 protected:
  NodeStatus onTick() override;
  /// Adds what the group knows to a failure raised by child `child`. Default: nothing.
  virtual void annotateFailure(Failure& /*failure*/, std::size_t /*child*/) const {}
  /// True when child `i` may start.
  bool ready(std::size_t i) const;

 private:
  Mode mode_;
  std::vector<std::pair<std::size_t, std::size_t>> constraints_;
};

/// A TaskGroup in SEQUENCE mode.
class SequenceTask : public TaskGroup
{
 public:
  /// An empty sequence.
  explicit SequenceTask(std::string name) : TaskGroup(std::move(name), Mode::SEQUENCE) {}
};

/// A TaskGroup in PARALLEL mode.
class ParallelTask : public TaskGroup
{
 public:
  /// An empty parallel group.
  explicit ParallelTask(std::string name) : TaskGroup(std::move(name), Mode::PARALLEL) {}
};

/// A sequence that is skipped when `skip` holds as it starts (checked again at every restart,
/// e.g. after a retry): it then succeeds at once without starting its children. BehaviorTree's
/// `_skipIf` precondition, for corrections that are only needed sometimes.
class SkipIfTask : public SequenceTask
{
 public:
  /// `skip` is asked at each start; a true answer makes the task succeed untouched.
  SkipIfTask(std::string name, std::function<bool()> skip)
      : SequenceTask(std::move(name)), skip_(std::move(skip))
  {
  }
  std::string kind() const override { return "SkipIf"; }

 protected:
  void onStart() override { skipped_ = skip_ && skip_(); }
  NodeStatus onTick() override { return skipped_ ? NodeStatus::SUCCEEDED : SequenceTask::onTick(); }

 private:
  std::function<bool()> skip_;
  bool skipped_ = false;
};

}  // namespace asm_executive
