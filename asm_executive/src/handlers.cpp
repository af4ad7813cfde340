/// @file handlers.cpp
/// RetryHandler, FallbackHandler, EscalateHandler.
#include <sstream>

#include "asm_executive/handlers.h"

namespace asm_executive
{
std::string describeLimits(const RetryLimits& limits)
{
  std::ostringstream s;
  bool first = true;
  for (const auto& l : limits)
  {
    if (l.second <= 0)
      continue;
    s << (first ? "" : " ") << failureTypeName(l.first) << ":" << l.second;
    first = false;
  }
  return s.str();
}

RetryHandler::RetryHandler(RetryLimits limits, double delay, const Clock* clock, OnRetry on_retry)
    : FailureHandler("Retry"),
      limits_(std::move(limits)),
      delay_(clock ? delay : 0.0),
      clock_(clock),
      on_retry_(std::move(on_retry))
{
}

Reaction RetryHandler::handle(Task& owner, const Failure& failure)
{
  const auto limit = limits_.find(failure.type);
  const int allowed = limit == limits_.end() ? 0 : limit->second;
  int& done = attempts_[failure.type];
  if (done >= allowed)
  {
    Failure f = failure;
    if (allowed > 0)
      f.history.push_back(owner.name() + ": contingency retries of " +
                          failureTypeName(failure.type) + " exhausted (" + std::to_string(allowed) +
                          ")");
    return Reaction::pass(std::move(f));
  }
  ++done;
  if (on_retry_)
    on_retry_(failure);
  retry_at_ = delay_ > 0.0 ? clock_->now() + delay_ : 0.0;
  preparing_ = prepare_ && prepare_types_.count(failure.type) > 0;
  if (preparing_)
    prepare_->reset();
  if (preparing_ || delay_ > 0.0)
    return poll(owner);
  return Reaction::retry();
}

Reaction RetryHandler::poll(Task& /*owner*/)
{
  if (preparing_)
  {
    const NodeStatus s = prepare_->tick();
    if (s == NodeStatus::RUNNING || s == NodeStatus::PENDING)
      return Reaction::wait();
    preparing_ = false;
  }
  if (clock_ && clock_->now() < retry_at_)
    return Reaction::wait();
  return Reaction::retry();
}

void RetryHandler::halt(Task& /*owner*/)
{
  if (preparing_)
    prepare_->halt();
  preparing_ = false;
}

void RetryHandler::reset()
{
  attempts_.clear();
  preparing_ = false;
  if (prepare_)
    prepare_->reset();
}

void RetryHandler::setPrepare(std::unique_ptr<Task> task, std::set<FailureType> types)
{
  prepare_ = std::move(task);
  prepare_types_ = std::move(types);
}

int RetryHandler::attempts(FailureType type) const
{
  const auto a = attempts_.find(type);
  return a == attempts_.end() ? 0 : a->second;
}

std::string RetryHandler::summary() const
{
  // Only the types retried so far (the limits are in the config): "Retry{BLOCKED 1/2}".
  std::ostringstream s;
  s << "Retry{";
  bool first = true;
  for (const auto& a : attempts_)
  {
    if (a.second <= 0)
      continue;
    const auto l = limits_.find(a.first);
    s << (first ? "" : " ") << failureTypeName(a.first) << " " << a.second << "/"
      << (l == limits_.end() ? 0 : l->second);
    first = false;
  }
  s << "}";
  return s.str();
}

FallbackHandler::FallbackHandler(std::string name, std::unique_ptr<Task> fallback,
                                 std::set<FailureType> types, int max_uses, OnUse on_use)
    : FailureHandler(std::move(name)),
      fallback_(std::move(fallback)),
      types_(std::move(types)),
      max_uses_(max_uses),
      on_use_(std::move(on_use))
{
}

Reaction FallbackHandler::handle(Task& owner, const Failure& failure)
{
  const bool matches = types_.empty() || types_.count(failure.type) > 0;
  if (!matches || !fallback_ || uses_ >= max_uses_)
    return Reaction::pass(failure);
  ++uses_;
  if (on_use_)
    on_use_(failure);
  original_ = failure;
  fallback_->reset();
  return poll(owner);
}

Reaction FallbackHandler::poll(Task& owner)
{
  switch (fallback_->tick())
  {
    case NodeStatus::SUCCEEDED:
      return Reaction::succeed();
    case NodeStatus::FAILED:
    {
      Failure f = fallback_->failure() ? *fallback_->failure() : original_;
      f.history.push_back(owner.name() + ": fallback " + fallback_->name() + " failed after " +
                          failureTypeName(original_.type));
      return Reaction::pass(std::move(f));
    }
    case NodeStatus::HALTED:
      return Reaction::pass(original_);
    default:
      return Reaction::wait();
  }
}

void FallbackHandler::halt(Task& /*owner*/)
{
  if (fallback_)
    fallback_->halt();
}

void FallbackHandler::reset()
{
  uses_ = 0;
  if (fallback_)
    fallback_->reset();
}

std::string FallbackHandler::summary() const
{
  std::ostringstream s;
  s << name() << "{" << (fallback_ ? fallback_->name() : "-") << " " << uses_ << "/" << max_uses_
    << "}";
  return s.str();
}

EscalateHandler::EscalateHandler(std::map<FailureType, FailureType> remap,
                                 std::set<FailureType> operator_only, std::string note,
                                 Annotator annotate)
    : FailureHandler("Escalate"),
      remap_(std::move(remap)),
      operator_only_(std::move(operator_only)),
      note_(std::move(note)),
      annotate_(std::move(annotate))
{
}

Reaction EscalateHandler::handle(Task& /*owner*/, const Failure& failure)
{
  Failure f = failure;
  const auto r = remap_.find(f.type);
  if (r != remap_.end())
  {
    f.history.push_back(std::string("escalated ") + failureTypeName(f.type) + " as " +
                        failureTypeName(r->second));
    f.type = r->second;
  }
  if (operator_only_.count(f.type) > 0)
    f.operator_only = true;
  if (annotate_)
    annotate_(f);
  if (!note_.empty())
    f.history.push_back(note_);
  ++escalated_;
  return Reaction::pass(std::move(f));
}

IgnoreHandler::IgnoreHandler(std::set<FailureType> types)
    : FailureHandler("Ignore"), types_(std::move(types))
{
}

Reaction IgnoreHandler::handle(Task& /*owner*/, const Failure& failure)
{
  if (!types_.count(failure.type))
    return Reaction::pass(failure);
  ++ignored_;
  return Reaction::succeed();
}

std::string IgnoreHandler::summary() const
{
  std::ostringstream s;
  s << "Ignore{";
  bool first = true;
  for (FailureType t : types_)
  {
    s << (first ? "" : " ") << failureTypeName(t);
    first = false;
  }
  s << "; " << ignored_ << " ignored}";
  return s.str();
}

std::string EscalateHandler::summary() const
{
  std::ostringstream s;
  s << "Escalate{";
  bool first = true;
  for (const auto& r : remap_)
  {
    s << (first ? "" : " ") << failureTypeName(r.first) << "->" << failureTypeName(r.second);
    first = false;
  }
  if (!operator_only_.empty())
  {
    s << (first ? "" : " ");
    bool first_type = true;
    for (FailureType t : operator_only_)
    {
      s << (first_type ? "" : ",") << failureTypeName(t);
      first_type = false;
    }
    s << "->operator";
  }
  s << "}";
  return s.str();
}

}  // namespace asm_executive
