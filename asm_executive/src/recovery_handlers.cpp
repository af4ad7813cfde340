/// @file recovery_handlers.cpp
/// RepairHandler (level 2), ReplanHandler (level 3), OperatorHandler (level 4).
#include <sstream>

#include "asm_executive/recovery_handlers.h"

namespace asm_executive
{
namespace
{
std::string answerNote(const char* level, OutcomeCode code, const std::string& message)
{
  std::string s = std::string(level) + ": " + outcomeName(code);
  if (!message.empty())
    s += " (" + message + ")";
  return s;
}

/// Safe states planned again when a setup task of the last one failed.
constexpr int MAX_SAFE_RETRIES = 2;

/// "ReturnComponent bx0_2, ReleaseBrace n1_0".
std::string describeSetup(const std::vector<SetupTaskParams>& setup)
{
  std::string s;
  for (const SetupTaskParams& t : setup)
    s += (s.empty() ? "" : ", ") + std::string(setupKindName(t.kind)) + " " + t.component_id;
  return s;
}
}  // namespace

ReplanQuery makeReplanQuery(const WorldState& world, const StepParams* failed,
                            const Failure* failure)
{
  ReplanQuery q;
  q.installed.assign(world.installed.begin(), world.installed.end());
  q.has_robot_pose = world.has_robot_pose;
  q.robot_pose = world.robot_pose;
  q.carried = world.carried;
  q.braced = world.braced;
  q.structure_dx = world.structure_dx;
  q.structure_dy = world.structure_dy;
  if (failed)
    q.impassable.push_back(ImpassableEdge{failed->source, failed->component, -1});
  if (failed && world.carried >= 0 && world.carried == failed->component)
  {
    // Holding the step's component: somewhere on its install drive, or at its end. After a
    // repair, on the drive as first planned: the repaired one starts where the robot stopped
    // (a turn in place there, say), and backing out along it goes nowhere.
    q.retrace = failed->carried_along.empty() ? failed->install_path : failed->carried_along;
    q.retrace_approach = failed->approach;
  }
  if (failure && failure->obstacle)
    q.obstacles.push_back(*failure->obstacle);
  return q;
}

RepairHandler::RepairHandler(RepairTarget& target, PlannerInterface& planner, WorldState& world,
                             int max_repairs)
    : FailureHandler("Repair"),
      target_(target),
      planner_(planner),
      world_(world),
      max_repairs_(max_repairs)
{
}

Reaction RepairHandler::handle(Task& /*owner*/, const Failure& failure)
{
  Failure f = failure;
  if (failure.operator_only)
    return Reaction::pass(std::move(f));
  if (attempts_ >= max_repairs_)
  {
    if (max_repairs_ > 0)
      f.history.push_back("repair: limit of " + std::to_string(max_repairs_) + " repairs of step " +
                          std::to_string(target_.stepIndex() + 1) + " reached");
    return Reaction::pass(std::move(f));
  }
  ++attempts_;
  ++world_.recoveries.repair;
  world_.recoveries.last_failure = failure.describe();
  const RepairAnswer answer = planner_.repair(target_.stepIndex(), failure);
  last_code_ = answer.code;
  if (answer.code == OutcomeCode::SUCCESS && answer.step)
  {
    ++world_.recoveries.repair_succeeded;
    target_.applyRepair(*answer.step, answer.following);
    return Reaction::resume();
  }
  f.history.push_back(answerNote("repair", answer.code, answer.message));
  return Reaction::pass(std::move(f));
}

std::string RepairHandler::summary() const
{
  std::ostringstream s;
  s << "Repair{" << attempts_ << "/" << max_repairs_;
  if (attempts_ > 0)
    s << " last " << outcomeName(last_code_);
  s << "}";
  return s.str();
}

ReplanHandler::ReplanHandler(SequenceTarget& target, PlannerInterface& planner, WorldState& world,
                             int max_replans)
    : FailureHandler("Replan"),
      target_(target),
      planner_(planner),
      world_(world),
      max_replans_(max_replans)
{
}

Reaction ReplanHandler::handle(Task& /*owner*/, const Failure& failure)
{
  Failure f = failure;
  if (failure.operator_only)
    return Reaction::pass(std::move(f));
  if (attempts_ >= max_replans_)
  {
    if (max_replans_ == 0)
      return Reaction::pass(std::move(f));
    f.history.push_back("replan: limit of " + std::to_string(max_replans_) + " re-plans reached");
    if (world_.carried < 0 && world_.braced < 0)
      return Reaction::pass(std::move(f));
    // No re-plan left, but the robot is still made safe first: the setup tasks alone.
    if (safeStatesSpent())
      return passUnsafe(std::move(f));
    ReplanQuery query = makeReplanQuery(world_, target_.failedStep(), &failure);
    query.setup_only = true;
    const ReplanAnswer answer = planner_.replan(query);
    if (answer.code != OutcomeCode::SUCCESS)
    {
      f.history.back() += "; " + answerNote("setup tasks", answer.code, answer.message);
      return Reaction::pass(std::move(f));
    }
    return passSafely(std::move(f), answer.safe_setup);
  }
  ++attempts_;
  ++world_.recoveries.replan;
  world_.recoveries.last_failure = failure.describe();
  const ReplanQuery query = makeReplanQuery(world_, target_.failedStep(), &failure);
  ReplanAnswer answer = planner_.replan(query);
  std::string note = answerNote("replan", answer.code, answer.message);
  if (answer.code == OutcomeCode::INFEASIBLE && !query.impassable.empty())
  {
    // Every other way on is infeasible: the failed edge is the only one left. Its failure came
    // from executing it (drift, a wedged base), so it is tried again from the clean state that
    // the setup tasks restore, with new paths, before the operator is asked.
    ReplanQuery again = query;
    again.impassable.clear();
    ReplanAnswer second = planner_.replan(again);
    note += "; with the failed edge allowed again: " + std::string(outcomeName(second.code));
    if (second.code == OutcomeCode::SUCCESS)
      answer = std::move(second);
  }
  last_code_ = answer.code;
  if (answer.code == OutcomeCode::SUCCESS)
  {
    ++world_.recoveries.replan_succeeded;
    safe_retries_ = 0;
    target_.replaceRemaining(answer);
    return Reaction::resume();
  }
  f.history.push_back(note);
  return passSafely(std::move(f), answer.safe_setup);
}

Reaction ReplanHandler::passSafely(Failure f, const std::vector<SetupTaskParams>& safe_setup)
{
  // No way on without the operator. The robot is not left holding the component (or the crane
  // the structure) while it waits: the setup tasks the planner still found bring it to a safe
  // state first, then an OperatorHold asks.
  if (!safe_setup.empty() && (world_.carried >= 0 || world_.braced >= 0))
  {
    // A setup task of the last safe state failed (no step failed): planned again from where
    // the robot stopped, a few times.
    if (safeStatesSpent())
      return passUnsafe(std::move(f));
    safe_retries_ = target_.failedStep() ? 0 : safe_retries_ + 1;
    Failure held = f;
    held.history.back() +=
        "; the robot was brought to a safe state first (" + describeSetup(safe_setup) + ")";
    if (target_.secureBeforeOperator(safe_setup, held))
      return Reaction::resume();
  }
  return Reaction::pass(std::move(f));
}

bool ReplanHandler::safeStatesSpent() const
{
  return !target_.failedStep() && safe_retries_ >= MAX_SAFE_RETRIES;
}

Reaction ReplanHandler::passUnsafe(Failure f)
{
  f.history.back() += "; the robot could not be brought to a safe state: its setup tasks failed " +
                      std::to_string(MAX_SAFE_RETRIES + 1) + " times in a row";
  return Reaction::pass(std::move(f));
}

std::string ReplanHandler::summary() const
{
  std::ostringstream s;
  s << "Replan{" << attempts_ << "/" << max_replans_;
  if (attempts_ > 0)
    s << " last " << outcomeName(last_code_);
  s << "}";
  return s.str();
}

OperatorHandler::OperatorHandler(SequenceTarget& target, OperatorInterface& op,
                                 PlannerInterface& planner, WorldState& world)
    : FailureHandler("Operator"), target_(target), op_(op), planner_(planner), world_(world)
{
}

Reaction OperatorHandler::handle(Task& /*owner*/, const Failure& failure)
{
  failure_ = failure;
  std::string reason;
  if (failure.history.empty())
    reason = "failure: " + failure.describe();
  else
    reason = "no automatic recovery: " + failure.history.back();
  return ask(reason);
}

Reaction OperatorHandler::ask(const std::string& reason)
{
  DecisionContext c;
  c.request_id = ++requests_;
  c.reason = reason;
  c.failure = failure_;
  const StepParams* step = target_.failedStep();
  c.step = step ? failure_.step : -1;
  c.component_id = step ? step->component_id : failure_.component_id;
  c.installed.assign(world_.installed.begin(), world_.installed.end());
  c.carried = world_.carried;
  c.braced = world_.braced;
  c.has_robot_pose = world_.has_robot_pose;
  c.robot_pose = world_.robot_pose;
  ++world_.recoveries.operator_requests;
  world_.recoveries.last_failure = failure_.describe();
  op_.request(c);
  waiting_ = true;
  return Reaction::wait();
}

Reaction OperatorHandler::poll(Task& /*owner*/)
{
  const Decision d = op_.poll();
  if (d.kind == DecisionKind::PENDING)
    return Reaction::wait();
  waiting_ = false;
  last_decision_ = decisionKindName(d.kind);
  switch (d.kind)
  {
    case DecisionKind::RETRY:
      target_.retryFailed();
      return Reaction::resume();
    case DecisionKind::DONE_BY_HAND:
    {
      world_.installed = std::set<int>(d.installed.begin(), d.installed.end());
      world_.carried = d.carried;
      world_.braced = d.braced;
      const ReplanAnswer answer = planner_.replan(makeReplanQuery(world_, nullptr, nullptr));
      ++world_.recoveries.replan;
      if (answer.code == OutcomeCode::SUCCESS)
      {
        ++world_.recoveries.replan_succeeded;
        target_.replaceRemaining(answer);
        return Reaction::resume();
      }
      failure_.history.push_back(
          answerNote("replan after DONE_BY_HAND", answer.code, answer.message));
      return ask("re-plan from the structure done by hand failed: " + failure_.history.back());
    }
    case DecisionKind::ABORT:
    default:
    {
      Failure f = failure_;
      f.history.push_back("operator: ABORT" +
                          (d.note.empty() ? std::string() : " (" + d.note + ")"));
      f.message = "aborted by the operator after " + std::string(failureTypeName(failure_.type)) +
                  (failure_.message.empty() ? "" : ": " + failure_.message);
      f.type = FailureType::ABORTED;
      f.operator_only = true;
      return Reaction::pass(std::move(f));
    }
  }
}

void OperatorHandler::halt(Task& /*owner*/)
{
  if (waiting_)
    op_.cancel();
  waiting_ = false;
}

std::string OperatorHandler::summary() const
{
  std::ostringstream s;
  s << "Operator{" << requests_ << " requests";
  if (waiting_)
    s << ", waiting";
  else if (!last_decision_.empty())
    s << ", last " << last_decision_;
  s << "}";
  return s.str();
}

}  // namespace asm_executive
