/// @file fakes.h
/// Scripted fakes for the executive tests: behaviours that succeed or fail with a type after N
/// polls (per call), a planner and an operator that count their calls, and a small plan.
#pragma once

#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "asm_executive/behaviour.h"
#include "asm_executive/operator_interface.h"
#include "asm_executive/planner_interface.h"

namespace asm_executive
{
namespace test
{
/// One call of a fake behaviour: after `polls` polls it succeeds or fails with `type`.
struct Script
{
  int polls = 1;
  bool succeed = true;
  FailureType type = FailureType::INTERNAL;
  double progress = 0.0;
  bool forever = false;   ///< never ends (stays RUNNING)
  bool has_pose = false;  ///< report `pose` as the robot pose (else (polls, 2, 0))
  Pose2D pose;

  static Script make(int polls, bool succeed, FailureType type, double progress, bool forever)
  {
    Script s;
    s.polls = polls;
    s.succeed = succeed;
    s.type = type;
    s.progress = progress;
    s.forever = forever;
    return s;
  }
  static Script ok(int polls = 1) { return make(polls, true, FailureType::INTERNAL, 1.0, false); }
  static Script fail(FailureType t, int polls = 1, double progress = 0.3)
  {
    return make(polls, false, t, progress, false);
  }
  static Script hang() { return make(1, true, FailureType::INTERNAL, 0.0, true); }
  /// Succeeds, reporting the robot at `at`.
  static Script okAt(const Pose2D& at)
  {
    Script s = ok();
    s.has_pose = true;
    s.pose = at;
    return s;
  }
};

class FakeFactory;

/// A behaviour that plays one Script per start().
class FakeBehaviour : public Behaviour
{
 public:
  explicit FakeBehaviour(FakeFactory& f) : factory_(f) {}
  ~FakeBehaviour() override;
  void start(const BehaviourParams& params) override;
  BehaviourResult poll() override;
  void halt() override;

 private:
  FakeFactory& factory_;
  Script script_;
  int polls_ = 0;
  bool running_ = false;
};

/// Scripts are looked up by "<subtask>/<Kind>/<component_id>", then "<subtask>/<Kind>", then
/// "<Kind>"; each start pops one; without a script the behaviour succeeds after
/// `default_polls` polls.
class FakeFactory : public BehaviourFactory
{
 public:
  std::map<std::string, std::deque<Script>> scripts;
  std::vector<std::string> started;            ///< keys of every start, in order
  std::vector<BehaviourParams> params;         ///< parameters of every start
  std::vector<std::string>* events = nullptr;  ///< shared log ("start <key>")
  int running = 0;                             ///< fakes currently running
  int halts = 0;                               ///< halt() calls on running fakes
  int default_polls = 2;                       ///< unscripted starts succeed after this many polls
  std::set<BehaviourKind> missing;             ///< kinds create() has no behaviour for

  /// Queues `count` copies of `s` for `key`.
  void add(const std::string& key, Script s, int count = 1)
  {
    for (int i = 0; i < count; ++i)
      scripts[key].push_back(s);
  }
  std::unique_ptr<Behaviour> create(BehaviourKind kind) override
  {
    if (missing.count(kind) > 0)
      return nullptr;
    return std::make_unique<FakeBehaviour>(*this);
  }
  static std::string keyOf(const BehaviourParams& p)
  {
    return p.subtask + "/" + behaviourKindName(p.kind) + "/" + p.component_id;
  }
  Script next(const BehaviourParams& p)
  {
    const std::string full = keyOf(p);
    started.push_back(full);
    params.push_back(p);
    if (events)
      events->push_back("start " + full);
    const std::string keys[] = {full, p.subtask + "/" + behaviourKindName(p.kind),
                                behaviourKindName(p.kind)};
    for (const std::string& k : keys)
    {
      auto it = scripts.find(k);
      if (it != scripts.end() && !it->second.empty())
      {
        Script s = it->second.front();
        it->second.pop_front();
        return s;
      }
    }
    return Script::ok(default_polls);
  }
  /// Starts whose key begins with `prefix`.
  int count(const std::string& prefix) const
  {
    return static_cast<int>(std::count_if(started.begin(), started.end(),
                                          [&](const std::string& s)
                                          { return s.compare(0, prefix.size(), prefix) == 0; }));
  }
};

inline FakeBehaviour::~FakeBehaviour()
{
  if (running_)
    --factory_.running;
}

inline void FakeBehaviour::start(const BehaviourParams& params)
{
  script_ = factory_.next(params);
  polls_ = 0;
  if (!running_)
    ++factory_.running;
  running_ = true;
}

inline BehaviourResult FakeBehaviour::poll()
{
  ++polls_;
  if (script_.forever || polls_ < script_.polls)
    return BehaviourResult::running(0.5);
  running_ = false;
  --factory_.running;
  BehaviourResult r = script_.succeed
                          ? BehaviourResult::succeeded()
                          : BehaviourResult::failed(script_.type, "scripted", script_.progress);
  r.has_robot_pose = true;
  r.robot_pose = script_.has_pose ? script_.pose : Pose2D{1.0 * polls_, 2.0, 0.0};
  return r;
}

inline void FakeBehaviour::halt()
{
  if (running_)
  {
    running_ = false;
    --factory_.running;
    ++factory_.halts;
  }
}

/// A planner whose answers are functions; counts calls and keeps the queries.
class FakePlanner : public PlannerInterface
{
 public:
  std::function<RepairAnswer(int, const Failure&)> on_repair;
  std::function<ReplanAnswer(const ReplanQuery&)> on_replan;
  int repair_calls = 0;
  int replan_calls = 0;
  std::vector<ReplanQuery> replan_queries;
  std::vector<Failure> repair_failures;
  std::vector<int> repair_steps;
  std::vector<std::string>* events = nullptr;

  RepairAnswer repair(int step, const Failure& failure) override
  {
    ++repair_calls;
    repair_steps.push_back(step);
    repair_failures.push_back(failure);
    if (events)
      events->push_back("repair " + std::to_string(step));
    if (on_repair)
      return on_repair(step, failure);
    RepairAnswer a;
    a.code = OutcomeCode::NO_REPAIR;
    a.message = "no other parameterisation";
    return a;
  }
  ReplanAnswer replan(const ReplanQuery& query) override
  {
    ++replan_calls;
    replan_queries.push_back(query);
    if (events)
      events->push_back("replan");
    if (on_replan)
      return on_replan(query);
    ReplanAnswer a;
    a.code = OutcomeCode::INFEASIBLE;
    a.message = "no plan";
    return a;
  }
};

/// An operator answering from a queue after `delay_polls` PENDING polls per request.
class FakeOperator : public OperatorInterface
{
 public:
  std::deque<Decision> answers;
  int delay_polls = 0;
  std::vector<DecisionContext> requests;
  int cancels = 0;
  std::vector<std::string>* events = nullptr;

  void request(const DecisionContext& c) override
  {
    requests.push_back(c);
    pending_ = delay_polls;
    if (events)
      events->push_back("operator");
  }
  Decision poll() override
  {
    if (pending_-- > 0 || answers.empty())
      return Decision::pending();
    Decision d = answers.front();
    answers.pop_front();
    return d;
  }
  void cancel() override { ++cancels; }

 private:
  int pending_ = 0;
};

/// A plan of `n` steps: component i ("c<i>") installed onto 0..i-1, with waypoints, markers
/// 4i..4i+3, connections to c<i-1>; step 1 needs a brace of c0, the last step a reposition.
inline PlanData makePlan(int n)
{
  PlanData plan;
  for (int i = 0; i < n; ++i)
  {
    StepParams s;
    s.component = i;
    s.component_id = "c" + std::to_string(i);
    s.approach = i % 2;
    for (int j = 0; j < i; ++j)
      s.source.push_back(j);
    s.storage = Pose2D{10.0 + i, -5.0, 1.57};
    s.retrieve_path = {Pose2D{0.0, 0.0, 0.0}, Pose2D{5.0 + i, -3.0, 1.57}};
    s.install_path = {Pose2D{5.0 + i, -3.0, 1.57}, Pose2D{2.0, 1.0 * i, 0.0},
                      Pose2D{1.0, 1.0 * i, 0.0}};
    for (int m = 0; m < 4; ++m)
      s.retrieve_markers.push_back(4 * i + m);
    s.install_markers = s.retrieve_markers;
    if (i > 0)
    {
      for (int m = 0; m < 4; ++m)
        s.install_markers.push_back(4 * (i - 1) + m);
      s.connections.push_back("c" + std::to_string(i - 1));
    }
    s.install_pose = {{1.0 * i, 0.5, 0.1, 0.0}};
    if (i == 1)
    {
      s.brace.needed = true;
      s.brace.component = 0;
      s.brace.component_id = "c0";
      s.brace.hook = Pose2D{0.5, 0.5, 0.0};
    }
    if (n > 1 && i == n - 1)
    {
      s.reposition.needed = true;
      s.reposition.component = 0;
      s.reposition.component_id = "c0";
      s.reposition.dx = 0.01;
    }
    s.cost = 10.0 + i;
    plan.steps.push_back(s);
  }
  return plan;
}

/// What a real planner would answer to `q` for `plan`'s goal: the steps of components not yet
/// installed, preceded by ReturnComponent (carried) and ReleaseBrace (braced).
inline ReplanAnswer completeFrom(const PlanData& plan, const ReplanQuery& q)
{
  ReplanAnswer a;
  a.code = OutcomeCode::SUCCESS;
  a.message = "re-planned";
  if (q.carried >= 0)
  {
    SetupTaskParams r;
    r.kind = SetupKind::RETURN_COMPONENT;
    r.component = q.carried;
    r.component_id = "c" + std::to_string(q.carried);
    r.path = {Pose2D{3.0, -3.0, 0.0}};
    r.slot = Pose2D{10.0 + q.carried, -5.0, 1.57};
    a.setup.push_back(r);
  }
  if (q.braced >= 0)
  {
    SetupTaskParams b;
    b.kind = SetupKind::RELEASE_BRACE;
    b.component = q.braced;
    b.component_id = "c" + std::to_string(q.braced);
    a.setup.push_back(b);
  }
  std::vector<int> installed = q.installed;
  for (const StepParams& s : plan.steps)
  {
    if (std::find(q.installed.begin(), q.installed.end(), s.component) != q.installed.end())
      continue;
    StepParams n = s;
    n.source = installed;
    n.approach = s.approach + 10;  // visibly a new parameterisation
    installed.push_back(s.component);
    std::sort(installed.begin(), installed.end());
    a.steps.push_back(n);
  }
  return a;
}

}  // namespace test
}  // namespace asm_executive
