/// @file handlers.h
/// Generic failure handlers, composable on any node: RetryHandler (the contingency level),
/// FallbackHandler (run another subtree instead) and EscalateHandler (annotate, retype and mark
/// failures on their way up).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "asm_executive/clock.h"
#include "asm_executive/task.h"

namespace asm_executive
{
/// Retries allowed per failure type (missing type: 0).
using RetryLimits = std::map<FailureType, int>;

/// "BLOCKED:2 STALLED:2".
std::string describeLimits(const RetryLimits& limits);

/// Level 1, contingency: "try again" for the failure types known to pass with it, at most
/// `limits[type]` times each, optionally after `delay` seconds of `clock`. Counters persist
/// across its own retries and are cleared when the owner is reset from above.
class RetryHandler : public FailureHandler
{
 public:
  /// Called on each retry (e.g. to count recoveries).
  using OnRetry = std::function<void(const Failure&)>;

  /// A delay > 0 needs a clock.
  explicit RetryHandler(RetryLimits limits, double delay = 0.0, const Clock* clock = nullptr,
                        OnRetry on_retry = {});

  Reaction handle(Task& owner, const Failure& failure) override;
  Reaction poll(Task& owner) override;
  void halt(Task& owner) override;
  void reset() override;
  std::string summary() const override;
  const Task* recoveryTask() const override { return preparing_ ? prepare_.get() : nullptr; }

  /// Runs `task` before each retry of a failure of `types` (e.g. an Align that localises the
  /// base before a blocked Goto drives again). How it ends does not matter: the retry follows.
  void setPrepare(std::unique_ptr<Task> task, std::set<FailureType> types);

  /// Retries done so far for `type`.
  int attempts(FailureType type) const;
  /// The limits.
  const RetryLimits& limits() const { return limits_; }

 private:
  RetryLimits limits_;
  double delay_;
  const Clock* clock_;
  OnRetry on_retry_;
  std::map<FailureType, int> attempts_;
  double retry_at_ = 0.0;
  std::unique_ptr<Task> prepare_;
  std::set<FailureType> prepare_types_;
  bool preparing_ = false;
};

/// Runs `fallback` when the owner fails with one of `types` (empty: any type): the fallback's
/// success makes the owner succeed, its failure is passed on. At most `max_uses` times until the
/// owner is reset.
class FallbackHandler : public FailureHandler
{
 public:
  /// Called each time the fallback starts (e.g. to count recoveries).
  using OnUse = std::function<void(const Failure&)>;

  /// Runs `fallback` for failures of `types` (empty: any), at most `max_uses` times.
  FallbackHandler(std::string name, std::unique_ptr<Task> fallback,
                  std::set<FailureType> types = {}, int max_uses = 1, OnUse on_use = {});

  Reaction handle(Task& owner, const Failure& failure) override;
  Reaction poll(Task& owner) override;
  void halt(Task& owner) override;
  void reset() override;
  std::string summary() const override;
  const Task* recoveryTask() const override { return fallback_.get(); }

  /// How often the fallback ran.
  int uses() const { return uses_; }

 private:
  std::unique_ptr<Task> fallback_;
  std::set<FailureType> types_;
  int max_uses_;
  OnUse on_use_;
  int uses_ = 0;
  Failure original_;
};

/// Makes an optional task: when the owner fails with one of `types` it counts as succeeded (e.g.
/// an Align on the way whose markers may be out of view); other failures are passed on.
class IgnoreHandler : public FailureHandler
{
 public:
  /// Ignores failures of `types`.
  explicit IgnoreHandler(std::set<FailureType> types);

  Reaction handle(Task& owner, const Failure& failure) override;
  std::string summary() const override;

  /// How many failures it ignored.
  int ignored() const { return ignored_; }

 private:
  std::set<FailureType> types_;
  int ignored_ = 0;
};

/// Passes every failure on after changing it: remaps types (`remap`), marks `operator_only` the
/// failure types that must skip automatic repair and re-plan (ESTOP, ...), runs `annotate`, and
/// appends `note` to the history. Never recovers anything.
class EscalateHandler : public FailureHandler
{
 public:
  /// Adds fields to a failure on its way up.
  using Annotator = std::function<void(Failure&)>;

  /// Remaps `remap`, marks `operator_only`, then annotates and notes.
  explicit EscalateHandler(std::map<FailureType, FailureType> remap = {},
                           std::set<FailureType> operator_only = {}, std::string note = {},
                           Annotator annotate = {});

  Reaction handle(Task& owner, const Failure& failure) override;
  std::string summary() const override;

  /// How many failures it escalated.
  int escalated() const { return escalated_; }

 private:
  std::map<FailureType, FailureType> remap_;
  std::set<FailureType> operator_only_;
  std::string note_;
  Annotator annotate_;
  int escalated_ = 0;
};

}  // namespace asm_executive
