/// @file task.cpp
/// Task ticking, halting, failure dispatch to handlers; TaskGroup.
#include <algorithm>

#include "asm_executive/task.h"

namespace asm_executive
{
const char* nodeStatusName(NodeStatus status)
{
  switch (status)
  {
    case NodeStatus::PENDING:
      return "PENDING";
    case NodeStatus::RUNNING:
      return "RUNNING";
    case NodeStatus::SUCCEEDED:
      return "SUCCEEDED";
    case NodeStatus::FAILED:
      return "FAILED";
    case NodeStatus::HALTED:
      return "HALTED";
  }
  return "PENDING";
}

Reaction FailureHandler::poll(Task& /*owner*/)
{
  return Reaction::pass(Failure::make(FailureType::INTERNAL, name_ + " waits but has no poll()"));
}

NodeStatus Task::tick()
{
  if (isTerminal(status_))
    return status_;
  if (waiting_handler_ >= 0)
  {
    const auto i = static_cast<std::size_t>(waiting_handler_);
    return react(handlers_[i]->poll(*this), i);
  }
  status_ = NodeStatus::RUNNING;
  if (!started_)
  {
    started_ = true;
    onStart();
  }
  const NodeStatus s = onTick();
  if (s == NodeStatus::FAILED)
  {
    Failure f = raised_ ? std::move(*raised_)
                        : Failure::make(FailureType::INTERNAL, name_ + " failed without a failure");
    raised_.reset();
    return dispatch(std::move(f), 0);
  }
  // onTick() reports RUNNING or SUCCEEDED; anything else is a bug in the subclass.
  status_ = s == NodeStatus::SUCCEEDED ? NodeStatus::SUCCEEDED : NodeStatus::RUNNING;
  return status_;
}

NodeStatus Task::dispatch(Failure failure, std::size_t first_handler)
{
  last_failure_ = failure;
  for (std::size_t i = first_handler; i < handlers_.size(); ++i)
  {
    Reaction r = handlers_[i]->handle(*this, failure);
    if (r.kind == Reaction::Kind::PASS)
    {
      failure = std::move(r.failure);
      last_failure_ = failure;
      continue;
    }
    return react(std::move(r), i);
  }
  waiting_handler_ = -1;
  failure_ = std::move(failure);
  status_ = NodeStatus::FAILED;
  return status_;
}

NodeStatus Task::react(Reaction reaction, std::size_t handler)
{
  waiting_handler_ = -1;
  switch (reaction.kind)
  {
    case Reaction::Kind::PASS:
      return dispatch(std::move(reaction.failure), handler + 1);
    case Reaction::Kind::RETRY:
      onReset();
      started_ = false;
      failure_.reset();
      status_ = NodeStatus::RUNNING;
      return status_;
    case Reaction::Kind::RESUME:
      failure_.reset();
      status_ = NodeStatus::RUNNING;
      return status_;
    case Reaction::Kind::WAIT:
      waiting_handler_ = static_cast<int>(handler);
      status_ = NodeStatus::RUNNING;
      return status_;
    case Reaction::Kind::SUCCEED:
      failure_.reset();
      status_ = NodeStatus::SUCCEEDED;
      return status_;
  }
  return status_;
}

void Task::halt()
{
  if (status_ != NodeStatus::RUNNING)
    return;
  if (waiting_handler_ >= 0)
  {
    handlers_[static_cast<std::size_t>(waiting_handler_)]->halt(*this);
    waiting_handler_ = -1;
  }
  onHalt();
  status_ = NodeStatus::HALTED;
}

void Task::reset()
{
  halt();
  onReset();
  for (auto& h : handlers_)
    h->reset();
  status_ = NodeStatus::PENDING;
  started_ = false;
  waiting_handler_ = -1;
  raised_.reset();
  failure_.reset();
}

void Task::reopen()
{
  if (status_ != NodeStatus::FAILED && status_ != NodeStatus::HALTED)
    return;
  failure_.reset();
  waiting_handler_ = -1;
  status_ = NodeStatus::RUNNING;
}

void Task::onHalt()
{
  for (auto& c : children_)
    c->halt();
}

void Task::onReset()
{
  for (auto& c : children_)
    c->reset();
}

NodeStatus Task::fail(Failure failure)
{
  raised_ = std::move(failure);
  return NodeStatus::FAILED;
}

Task& Task::addChild(std::unique_ptr<Task> child)
{
  child->parent_ = this;
  children_.push_back(std::move(child));
  return *children_.back();
}

Task& Task::insertChild(std::size_t i, std::unique_ptr<Task> child)
{
  child->parent_ = this;
  const auto at = children_.begin() + static_cast<std::ptrdiff_t>(std::min(i, children_.size()));
  return **children_.insert(at, std::move(child));
}

FailureHandler& Task::addHandler(std::unique_ptr<FailureHandler> handler)
{
  handlers_.push_back(std::move(handler));
  return *handlers_.back();
}

void Task::replaceChild(std::size_t i, std::unique_ptr<Task> child)
{
  children_.at(i)->halt();
  child->parent_ = this;
  children_[i] = std::move(child);
}

void Task::eraseChildrenFrom(std::size_t first)
{
  for (std::size_t i = first; i < children_.size(); ++i)
    children_[i]->halt();
  if (first < children_.size())
    children_.erase(children_.begin() + static_cast<std::ptrdiff_t>(first), children_.end());
}

void Task::eraseChild(std::size_t i)
{
  children_.at(i)->halt();
  children_.erase(children_.begin() + static_cast<std::ptrdiff_t>(i));
}

void TaskGroup::addSerialConstraint(std::size_t before, std::size_t after)
{
  constraints_.emplace_back(before, after);
}

int TaskGroup::failedChild() const
{
  for (std::size_t i = 0; i < children_.size(); ++i)
    if (children_[i]->status() == NodeStatus::FAILED)
      return static_cast<int>(i);
  return -1;
}

bool TaskGroup::ready(std::size_t i) const
{
  if (mode_ == Mode::SEQUENCE)
  {
    for (std::size_t j = 0; j < i; ++j)
      if (children_[j]->status() != NodeStatus::SUCCEEDED)
        return false;
    return true;
  }
  for (const auto& c : constraints_)
    if (c.second == i && c.first < children_.size() &&
        children_[c.first]->status() != NodeStatus::SUCCEEDED)
      return false;
  return true;
}

NodeStatus TaskGroup::onTick()
{
  for (std::size_t i = 0; i < children_.size(); ++i)
  {
    Task& c = *children_[i];
    if (c.status() == NodeStatus::SUCCEEDED || !ready(i))
      continue;
    if (c.status() == NodeStatus::HALTED)
      c.reset();
    if (c.tick() == NodeStatus::FAILED)
    {
      for (auto& other : children_)
        other->halt();
      Failure f =
          c.failure() ? *c.failure() : Failure::make(FailureType::INTERNAL, c.name() + " failed");
      annotateFailure(f, i);
      return fail(std::move(f));
    }
  }
  const bool all_done =
      std::all_of(children_.begin(), children_.end(),
                  [](const auto& t) { return t->status() == NodeStatus::SUCCEEDED; });
  return all_done ? NodeStatus::SUCCEEDED : NodeStatus::RUNNING;
}

}  // namespace asm_executive
