/// @file executive.cpp
/// The Executive facade.
#include "asm_executive/executive.h"

namespace asm_executive
{
namespace
{
ExecutiveContext makeContext(const ExecutiveConfig& config, BehaviourFactory& behaviours,
                             PlannerInterface& planner, OperatorInterface* op, WorldState& world,
                             const Clock& clock, const std::function<void()>& journal)
{
  ExecutiveContext c;
  c.journal = &journal;
  c.config = &config;
  c.behaviours = &behaviours;
  c.planner = &planner;
  c.op = op;
  c.world = &world;
  c.clock = &clock;
  return c;
}
}  // namespace

Executive::Executive(ExecutiveConfig config, BehaviourFactory& behaviours,
                     PlannerInterface& planner, OperatorInterface* op, const Clock& clock)
    : config_(std::move(config)),
      template_(makeContext(config_, behaviours, planner, op, world_, clock, journal_))
{
}

void Executive::load(const PlanData& plan)
{
  if (tree_)
    tree_->halt();
  tree_.reset();
  world_ = WorldState();
  world_.installed = std::set<int>(plan.initial.begin(), plan.initial.end());
  tree_ = template_.instantiate(plan);
}

OutcomeCode Executive::resume(const Progress& progress, std::string* message)
{
  if (tree_)
    tree_->halt();
  tree_.reset();
  world_ = WorldState();
  applyProgress(progress, world_);
  ++world_.recoveries.replan;
  const ReplanAnswer answer =
      template_.context().planner->replan(makeReplanQuery(world_, nullptr, nullptr));
  if (message)
    *message = answer.message;
  if (answer.code != OutcomeCode::SUCCESS)
    return answer.code;
  ++world_.recoveries.replan_succeeded;
  PlanData plan;
  plan.initial = progress.installed;
  plan.setup = answer.setup;
  plan.steps = answer.steps;
  tree_ = template_.instantiate(plan);
  return OutcomeCode::SUCCESS;
}

void Executive::resumeSaved(const Progress& progress)
{
  if (tree_)
    tree_->halt();
  tree_.reset();
  world_ = WorldState();
  applyProgress(progress, world_);
  PlanData plan;
  plan.initial = progress.installed;
  plan.steps.assign(progress.steps.begin() + progress.next_step, progress.steps.end());
  tree_ = template_.instantiate(plan);
}

NodeStatus Executive::tick()
{
  return tree_ ? tree_->tick() : NodeStatus::PENDING;
}

void Executive::halt()
{
  if (tree_)
    tree_->halt();
}

NodeStatus Executive::status() const
{
  return tree_ ? tree_->status() : NodeStatus::PENDING;
}

const std::optional<Failure>& Executive::failure() const
{
  static const std::optional<Failure> NONE;
  return tree_ ? tree_->failure() : NONE;
}

std::vector<NodeSnapshot> Executive::snapshot() const
{
  return tree_ ? snapshotTree(*tree_) : std::vector<NodeSnapshot>();
}

std::vector<uint8_t> Executive::signature() const
{
  return tree_ ? treeSignature(*tree_) : std::vector<uint8_t>();
}

Progress Executive::progress() const
{
  if (!tree_)
    return makeProgress(world_, {}, 0);
  return makeProgress(world_, tree_->planSteps(), tree_->nextStep());
}

}  // namespace asm_executive
