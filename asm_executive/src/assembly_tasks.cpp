/// @file assembly_tasks.cpp
/// SubTask, AssembleComponent, AssembleStructure.
#include <sstream>

#include "asm_executive/assembly_tasks.h"
#include "asm_executive/task_template.h"

namespace asm_executive
{
const char* subTaskName(SubTaskKind kind)
{
  switch (kind)
  {
    case SubTaskKind::RETRIEVE_COMPONENT:
      return "RetrieveComponent";
    case SubTaskKind::BRACE_STRUCTURE:
      return "BraceStructure";
    case SubTaskKind::REPOSITION_STRUCTURE:
      return "RepositionStructure";
    case SubTaskKind::INSTALL_COMPONENT:
      return "InstallComponent";
  }
  return "RetrieveComponent";
}

SubTask::SubTask(std::string name, std::string params_summary, DoneCheck already_done)
    : SequenceTask(std::move(name)),
      params_summary_(std::move(params_summary)),
      already_done_(std::move(already_done))
{
}

std::string SubTask::summary() const
{
  if (skipped_.empty())
    return params_summary_;
  return params_summary_ + (params_summary_.empty() ? "" : "; ") + "skipped: " + skipped_;
}

void SubTask::onStart()
{
  skipped_ = already_done_ ? already_done_() : std::string();
}

NodeStatus SubTask::onTick()
{
  if (!skipped_.empty())
    return NodeStatus::SUCCEEDED;
  return SequenceTask::onTick();
}

void SubTask::onReset()
{
  skipped_.clear();
  SequenceTask::onReset();
}

void SubTask::annotateFailure(Failure& failure, std::size_t child) const
{
  if (failure.subtask.empty())
    failure.subtask = name();
  const double n = childCount() > 0 ? static_cast<double>(childCount()) : 1.0;
  failure.subtask_progress = (static_cast<double>(child) + failure.progress) / n;
}

namespace
{
/// True when the step braces the component it installs (a beam that hangs once installed): the
/// crane can hold it only once it is part of the structure, so the brace follows the install.
bool bracesItself(const StepParams& step)
{
  return step.brace.needed && step.brace.component == step.component;
}
}  // namespace

AssembleComponent::AssembleComponent(const StepParams& step, int index, TaskTemplate& tmpl,
                                     WorldState& world)
    : TaskGroup("AssembleComponent", tmpl.context().config->crane_parallel || bracesItself(step)
                                         ? Mode::PARALLEL
                                         : Mode::SEQUENCE),
      step_(step),
      index_(index),
      template_(tmpl),
      world_(world)
{
  for (int k = 0; k < SUBTASK_COUNT; ++k)
    addChild(template_.buildSubTask(step_, index_, static_cast<SubTaskKind>(k)));
  if (bracesItself(step_))
  {
    // Retrieve, install, then brace the installed (hanging) beam, then reposition.
    addSerialConstraint(0, 3);
    addSerialConstraint(3, 1);
    addSerialConstraint(1, 2);
  }
  else if (mode() == Mode::PARALLEL)
  {
    // The robot retrieves while the crane braces and repositions; installing waits for both.
    addSerialConstraint(1, 2);
    addSerialConstraint(0, 3);
    addSerialConstraint(1, 3);
    addSerialConstraint(2, 3);
  }
}

void AssembleComponent::applyRepair(const StepParams& step,
                                    const std::vector<StepParams>& following)
{
  // Repaired while carrying: the robot is somewhere on the install drive it began with. (A
  // repair before the grasp changes the drive the robot will begin with.)
  std::vector<Pose2D> along;
  if (world_.carried == step_.component)
    along = step_.carried_along.empty() ? step_.install_path : step_.carried_along;
  step_ = step;
  step_.carried_along = std::move(along);
  ++repairs_;
  rebuildUnfinished();
  if (!following.empty() && following_sink_)
    following_sink_(index_ + 1, following);
}

void AssembleComponent::retryFromFailure()
{
  rebuildUnfinished();
  reopen();
}

void AssembleComponent::restartAfterSetup()
{
  rebuildUnfinished(true);
  reopen();
}

void AssembleComponent::rebuildUnfinished(bool after_setup)
{
  const auto install = static_cast<std::size_t>(SubTaskKind::INSTALL_COMPONENT);
  const bool carried = world_.carried == step_.component && !after_setup;
  const bool installed = world_.installed.count(step_.component) > 0 ||
                         child(install).status() == NodeStatus::SUCCEEDED;
  for (int k = 0; k < SUBTASK_COUNT; ++k)
  {
    const auto i = static_cast<std::size_t>(k);
    bool rebuild = child(i).status() != NodeStatus::SUCCEEDED;
    // A component that is no longer held (dropped, put back) must be retrieved again.
    if (k == static_cast<int>(SubTaskKind::RETRIEVE_COMPONENT) && !carried && !installed)
      rebuild = true;
    // A brace the setup released is made again (the rebuilt task skips itself if it holds).
    if (k == static_cast<int>(SubTaskKind::BRACE_STRUCTURE) && after_setup && step_.brace.needed)
      rebuild = true;
    if (rebuild)
      replaceChild(i, template_.buildSubTask(step_, index_, static_cast<SubTaskKind>(k)));
  }
}

std::string AssembleComponent::summary() const
{
  std::ostringstream s;
  s << "step " << index_ + 1 << ": " << describeStep(step_);
  if (repairs_ > 0)
    s << "; repaired " << repairs_ << "x";
  return s.str();
}

void AssembleComponent::annotateFailure(Failure& failure, std::size_t child) const
{
  failure.step = index_;
  failure.component_id = step_.component_id;
  failure.carrying = world_.carried >= 0 && world_.carried == step_.component;
  failure.structure_dx = world_.structure_dx;
  failure.structure_dy = world_.structure_dy;
  if (failure.subtask.empty())
    failure.subtask = subTaskName(static_cast<SubTaskKind>(child));
}

OperatorHold::OperatorHold(Failure failure) : Task("OperatorHold"), failure_(std::move(failure)) {}

std::string OperatorHold::summary() const
{
  return raised_ ? "released after: " + failure_.describe() : "holds for: " + failure_.describe();
}

NodeStatus OperatorHold::onTick()
{
  if (raised_)
    return NodeStatus::SUCCEEDED;
  raised_ = true;
  return fail(failure_);
}

AssembleStructure::AssembleStructure(const PlanData& plan, TaskTemplate& tmpl)
    : SequenceTask("AssembleStructure"), template_(tmpl)
{
  appendPlan(plan.setup, plan.steps);
}

void AssembleStructure::appendPlan(const std::vector<SetupTaskParams>& setup,
                                   const std::vector<StepParams>& steps)
{
  ++generation_;
  current_.clear();
  for (const SetupTaskParams& s : setup)
    addChild(template_.buildSetupTask(s));
  for (std::size_t i = 0; i < steps.size(); ++i)
  {
    std::unique_ptr<AssembleComponent> c = template_.buildStep(steps[i], static_cast<int>(i));
    c->setFollowingSink([this](int from, const std::vector<StepParams>& following)
                        { replaceFollowing(from, following); });
    current_.push_back(c.get());
    addChild(std::move(c));
  }
}

std::vector<StepParams> AssembleStructure::planSteps() const
{
  std::vector<StepParams> steps;
  steps.reserve(current_.size());
  for (const AssembleComponent* c : current_)
    steps.push_back(c->step());
  return steps;
}

const StepParams* AssembleStructure::failedStep() const
{
  const int i = failedChild();
  if (i < 0)
    return nullptr;
  auto at = static_cast<std::size_t>(i);
  if (dynamic_cast<const OperatorHold*>(&child(at)) && at + 1 < childCount())
    ++at;  // the hold stands in front of the step it was made for
  const auto* c = dynamic_cast<const AssembleComponent*>(&child(at));
  return c ? &c->step() : nullptr;
}

bool AssembleStructure::secureBeforeOperator(const std::vector<SetupTaskParams>& setup,
                                             const Failure& failure)
{
  const int i = failedChild();
  if (i < 0)
    return false;
  auto at = static_cast<std::size_t>(i);
  if (dynamic_cast<OperatorHold*>(&child(at)))
    return false;
  if (!dynamic_cast<AssembleComponent*>(&child(at)))
  {
    // A setup task failed (a ReturnComponent BLOCKED on its way to the slot): it, and the setup
    // tasks and the hold after it, make way for `setup`, planned from where the robot stopped.
    while (at < childCount() && !dynamic_cast<AssembleComponent*>(&child(at)))
      eraseChild(at);
  }
  // The step stays FAILED (not halted, so not reset: a reposition it made is not made twice)
  // until the operator's RETRY releases the hold (retryFailed()).
  for (const SetupTaskParams& s : setup)
    insertChild(at++, template_.buildSetupTask(s));
  Failure held = failure;
  held.operator_only = true;
  insertChild(at, std::make_unique<OperatorHold>(std::move(held)));
  return true;
}

void AssembleStructure::replaceRemaining(const ReplanAnswer& answer)
{
  std::size_t first = 0;
  while (first < childCount() && child(first).status() == NodeStatus::SUCCEEDED)
    ++first;
  eraseChildrenFrom(first);
  appendPlan(answer.setup, answer.steps);
}

void AssembleStructure::retryFailed()
{
  const int i = failedChild();
  if (i < 0)
    return;
  const auto at = static_cast<std::size_t>(i);
  Task& c = child(at);
  if (auto* step = dynamic_cast<AssembleComponent*>(&c))
  {
    step->retryFromFailure();
    return;
  }
  c.reset();
  if (dynamic_cast<OperatorHold*>(&c) && at + 1 < childCount() &&
      child(at + 1).status() == NodeStatus::FAILED)
    if (auto* held = dynamic_cast<AssembleComponent*>(&child(at + 1)))
      held->restartAfterSetup();
}

void AssembleStructure::replaceFollowing(int from_step, const std::vector<StepParams>& following)
{
  for (std::size_t j = 0; j < following.size(); ++j)
  {
    const auto idx = static_cast<std::size_t>(from_step) + j;
    if (idx >= current_.size() || current_[idx]->status() != NodeStatus::PENDING)
      continue;
    for (std::size_t pos = 0; pos < childCount(); ++pos)
    {
      if (&child(pos) != current_[idx])
        continue;
      std::unique_ptr<AssembleComponent> c =
          template_.buildStep(following[j], static_cast<int>(idx));
      c->setFollowingSink([this](int from, const std::vector<StepParams>& f)
                          { replaceFollowing(from, f); });
      current_[idx] = c.get();
      replaceChild(pos, std::move(c));
      break;
    }
  }
}

int AssembleStructure::nextStep() const
{
  for (std::size_t i = 0; i < current_.size(); ++i)
    if (current_[i]->status() != NodeStatus::SUCCEEDED)
      return static_cast<int>(i);
  return static_cast<int>(current_.size());
}

std::string AssembleStructure::summary() const
{
  std::ostringstream s;
  s << "plan " << generation_ << ": " << current_.size() << " steps, next step " << nextStep() + 1;
  return s.str();
}

}  // namespace asm_executive
