#include "asm_planner/search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "search_internal.h"

namespace asm_planner
{
namespace
{
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<int> installedList(const Word* s, int n)
{
  std::vector<int> out;
  for (int i = 0; i < n; ++i)
    if (testBit(s, i))
      out.push_back(i);
  return out;
}

/// Adds one search's work to the total of a method that runs several (base iterations,
/// anytime and escalating runs).
void addWork(SearchStats& total, const SearchStats& run)
{
  total.expansions += run.expansions;
  total.generated += run.generated;
  total.edges_evaluated += run.edges_evaluated;
  total.edges_impassable += run.edges_impassable;
  total.dead_ends += run.dead_ends;
}
}  // namespace

std::string AssemblyPlanner::Budget::describe() const
{
  std::ostringstream out;
  if (std::isfinite(evaluations))
    out << "the budget of " << static_cast<uint64_t>(std::max(0.0, evaluations))
        << " edge evaluations (time limit " << seconds << " s)";
  else
    out << "the time limit of " << seconds << " s";
  return out.str();
}

PlanResult AssemblyPlanner::solve(const Word* initial, int start_position)
{
  PlanResult result;
  const int words = graph_.words();
  const int n = graph_.components();
  const int k = graph_.model().approachCount();
  if (!(options_.time_limit > 0.0) || !std::isfinite(options_.time_limit))
  {
    result.outcome = Outcome::failure(StatusCode::INVALID_REQUEST,
                                      "time limit must be a positive number of seconds");
    return result;
  }
  std::vector<Word> s(words, 0);
  if (initial)
    std::copy(initial, initial + words, s.begin());
  if (!graph_.isValid(s.data()))
  {
    result.outcome =
        Outcome::failure(StatusCode::INVALID_REQUEST,
                         "the initial structure state is not a valid partial structure");
    return result;
  }
  if (start_position < START_POSITION || start_position >= n * k)
  {
    result.outcome =
        Outcome::failure(StatusCode::INVALID_REQUEST, "robot start position out of range");
    return result;
  }
  if (!std::isfinite(options_.weight) || options_.weight < 1.0 || options_.weight > MAX_WEIGHT)
  {
    result.outcome = Outcome::failure(
        StatusCode::INVALID_REQUEST,
        "weight must be a number between 1 and 100, found " + std::to_string(options_.weight));
    return result;
  }
  if (!(options_.escalate_after >= 0.0 && options_.escalate_after < 1.0) ||
      (options_.escalate_after > 0.0 && options_.anytime))
  {
    result.outcome = Outcome::failure(
        StatusCode::INVALID_REQUEST,
        "escalate_after must be in [0, 1) and not combined with anytime, found " +
            std::to_string(options_.escalate_after) + (options_.anytime ? " with anytime" : ""));
    return result;
  }
  if (options_.threads < 1 || options_.threads > 64)
  {
    result.outcome =
        Outcome::failure(StatusCode::INVALID_REQUEST, "threads must be between 1 and 64, found " +
                                                          std::to_string(options_.threads));
    return result;
  }
  if (!(options_.base_fallback_after >= 0.0 && options_.base_fallback_after < 1.0))
  {
    result.outcome = Outcome::failure(StatusCode::INVALID_REQUEST,
                                      "base_fallback_after must be in [0, 1), found " +
                                          std::to_string(options_.base_fallback_after));
    return result;
  }
  const Budget budget{options_.time_limit, options_.max_evaluations > 0
                                               ? static_cast<double>(options_.max_evaluations)
                                               : std::numeric_limits<double>::infinity()};
  if (options_.graph == GraphKind::BASE)
    return solveBase(s.data(), start_position, budget);
  if (options_.base_fallback_after > 0.0)
    return searchWithFallback(s.data(), start_position, budget);
  return search(s.data(), start_position, budget, options_.impassable);
}

PlanResult AssemblyPlanner::searchWithFallback(const Word* initial, int start_position,
                                               const Budget& budget)
{
  const auto t0 = Clock::now();
  const Budget first_budget = budget.part(options_.base_fallback_after);
  PlanResult first = search(initial, start_position, first_budget, options_.impassable);
  // An INFEASIBLE that dropped dead ends is no proof: it takes drives RRTConnect did not find to
  // stay impassable in larger structures, where it may find them. So the base-graph method,
  // which evaluates every edge it uses, still gets its turn.
  const bool unproved = first.outcome.code == StatusCode::INFEASIBLE && first.stats.dead_ends > 0;
  if (first.outcome.code != StatusCode::TIMEOUT && !unproved)
    return first;
  // The base-graph plan is not bounded by the weight anyway: its symbolic search gets at least
  // weight 2, or it meets the optimal search's ties (it times out on a 4 x 4 lattice at 1).
  const SearchOptions kept = options_;
  options_.graph = GraphKind::BASE;
  options_.weight = std::max(options_.weight, 2.0);
  // After an early INFEASIBLE the base-graph method gets no more than after a TIMEOUT, its own
  // share: the rest is the time of the caller's fallbacks (campaign run 40's lattice re-plan).
  Budget left = budget.after(since(t0), first.stats.edges_evaluated);
  if (unproved)
  {
    const Budget share = budget.part(1.0 - options_.base_fallback_after);
    left = {std::min(left.seconds, share.seconds), std::min(left.evaluations, share.evaluations)};
  }
  PlanResult base = solveBase(initial, start_position, left);
  options_ = kept;
  SearchStats total = first.stats;
  addWork(total, base.stats);
  total.iterations = base.stats.iterations;
  total.cost_bound = first.stats.cost_bound;
  total.seconds = since(t0);
  const std::string after =
      unproved ? "the extended search found no plan (" + first.outcome.message + ")"
               : "the extended search found no plan within " + first_budget.describe() + " (" +
                     first.outcome.message + ")";
  if (!base.outcome.ok())
  {
    first.stats = total;
    first.outcome.message = after + "; the base-graph method then: " + base.outcome.message;
    return first;
  }
  total.weight = total.cost_bound > 0.0 ? base.plan.cost / total.cost_bound : 0.0;
  total.cost_bound = std::min(total.cost_bound, base.plan.cost);
  base.stats = total;
  base.outcome.message = "base-graph fallback, " + after + ": " + base.outcome.message;
  return base;
}

PlanResult AssemblyPlanner::solveBase(const Word* initial, int start_position, const Budget& budget)
{
  const auto t0 = Clock::now();
  const int words = graph_.words();
  const int k = graph_.model().approachCount();
  std::vector<ImpassableEdge> impassable = options_.impassable;
  SearchStats total;
  total.iterations = 0;
  std::string last_failure;
  std::vector<int> impassable_by_component(graph_.model().size(), 0);
  while (total.iterations < options_.max_iterations)
  {
    ++total.iterations;
    const Budget left = budget.after(since(t0), total.edges_evaluated);
    PlanResult candidate =
        !left.spent() ? search(initial, ANY_POSITION, left, impassable) : PlanResult();
    if (left.spent())
      candidate.outcome = Outcome::failure(StatusCode::TIMEOUT, "budget spent");
    addWork(total, candidate.stats);
    if (!candidate.outcome.ok())
    {
      candidate.stats = total;
      candidate.stats.seconds = since(t0);
      // Said of the method: the last candidate search found no sequence the failed
      // instantiations left open; the edges were evaluated instantiating the candidates.
      if (candidate.outcome.code == StatusCode::INFEASIBLE && total.iterations > 1)
      {
        candidate.outcome.message =
            "no feasible assembly sequence: no candidate sequence left after " +
            std::to_string(total.iterations - 1) + " candidate sequences (" +
            impassableSummary(graph_.model(), total.edges_impassable, total.edges_evaluated,
                              impassable_by_component) +
            ")" + (last_failure.empty() ? "" : " (last: " + last_failure + ")");
      }
      // Said of the method, not of the candidate search that met the end of its time (that
      // one had only what the earlier candidates left).
      if (candidate.outcome.code == StatusCode::TIMEOUT)
        candidate.outcome.message =
            budget.describe() + " reached after " + std::to_string(total.iterations - 1) +
            " candidate sequences" +
            (last_failure.empty() ? "" : " (last instantiation failure: " + last_failure + ")");
      return candidate;
    }
    // Instantiate step by step from where the robot actually is; the cheapest feasible
    // approach pose for each step (others would invalidate nothing, but the paper's method
    // does not search them: a step with none fails the candidate).
    Plan& plan = candidate.plan;
    int position = start_position;
    std::vector<Word> s(initial, initial + words);
    bool failed = false;
    plan.cost = 0.0;
    for (PlanStep& step : plan.steps)
    {
      EdgeCost best;
      best.feasible = false;
      int best_k = -1;
      for (int a = 0; a < k; ++a)
      {
        if (isImpassable(s.data(), step.component, a, impassable))
          continue;
        const EdgeCost e = costs_.evaluate(query(s.data(), step.component, a, position));
        ++total.edges_evaluated;
        if (!e.feasible)
        {
          ++total.edges_impassable;
          ++impassable_by_component[step.component];
          last_failure = e.reason;
          continue;
        }
        if (best_k < 0 || e.cost < best.cost)
        {
          best = e;
          best_k = a;
        }
      }
      if (best_k < 0)
      {
        impassable.push_back(ImpassableEdge{step.source, step.component, -1});
        failed = true;
        break;
      }
      step.approach = best_k;
      step.from_position = position;
      step.robot_from = robotPose(position);
      applyEvaluation(step, best);
      fillStepParameters(step, graph_.model());
      plan.cost += step.cost;
      setBit(s.data(), step.component);
      position = step.component * k + best_k;
    }
    if (!failed)
    {
      plan.graph = "base";
      plan.search = "iterative";
      plan.cost_model = costs_.name();
      candidate.stats = total;
      candidate.stats.seconds = since(t0);
      candidate.outcome =
          Outcome::success("plan of " + std::to_string(plan.steps.size()) + " steps after " +
                           std::to_string(total.iterations) + " candidate sequences");
      return candidate;
    }
  }
  PlanResult result;
  result.stats = total;
  result.stats.seconds = since(t0);
  // The iteration budget is spent, which proves nothing: a limit like the time limit.
  result.outcome = Outcome::failure(StatusCode::TIMEOUT,
                                    "iteration limit: no candidate sequence instantiated in " +
                                        std::to_string(total.iterations) +
                                        " iterations (last: " + last_failure + ")");
  return result;
}

PlanResult AssemblyPlanner::search(const Word* initial, int start_position, const Budget& budget,
                                   const std::vector<ImpassableEdge>& impassable)
{
  if (options_.escalate_after > 0.0)
    return searchEscalating(initial, start_position, budget, impassable);
  if (!options_.anytime)
    return searchWeighted(initial, start_position, budget, impassable, options_.weight);
  // Restarting weighted A*: every run is a complete weighted search; the evaluator's cache makes
  // the later runs cheap. The best plan and the best proven bound are kept.
  const auto t0 = Clock::now();
  PlanResult best;
  SearchStats total;
  total.runs = 0;
  double bound = 0.0;
  for (double w = options_.weight;; w = w - 1.0 < 0.02 ? 1.0 : 1.0 + 0.5 * (w - 1.0))
  {
    const Budget left = budget.after(since(t0), total.edges_evaluated);
    if (left.spent())
      break;
    PlanResult run = searchWeighted(initial, start_position, left, impassable, w);
    ++total.runs;
    addWork(total, run.stats);
    bound = std::max(bound, run.stats.cost_bound);
    const bool better = run.outcome.ok() && (!best.outcome.ok() || run.plan.cost < best.plan.cost);
    if (better || total.runs == 1)
    {
      best.outcome = run.outcome;
      best.plan = run.plan;
    }
    if (run.outcome.ok())
      total.weight = w;  // the best plan costs at most w times the optimum
    if (!run.outcome.ok() || w <= 1.0)
      break;  // INFEASIBLE stays infeasible with a smaller weight; a timed-out run has no time
  }
  total.cost_bound = best.outcome.ok() ? std::min(bound, best.plan.cost) : bound;
  total.seconds = since(t0);
  best.stats = total;
  if (best.outcome.ok())
    best.outcome.message += " (anytime: " + std::to_string(total.runs) + " runs, weight " +
                            std::to_string(total.weight) + ")";
  return best;
}

PlanResult AssemblyPlanner::searchEscalating(const Word* initial, int start_position,
                                             const Budget& budget,
                                             const std::vector<ImpassableEdge>& impassable)
{
  // A weighted search that meets many dead ends late (states from which a component can no
  // longer be carried in) can spend any time limit on them; a larger weight dives past them.
  const auto t0 = Clock::now();
  PlanResult run;
  SearchStats total;
  total.runs = 0;
  double bound = 0.0;
  for (double w = options_.weight;; w = std::min(MAX_WEIGHT, 2.0 * w))
  {
    const Budget left = budget.after(since(t0), total.edges_evaluated);
    if (left.spent() && total.runs > 0)
      break;
    const bool last = w >= MAX_WEIGHT;
    run = searchWeighted(initial, start_position, last ? left : left.part(options_.escalate_after),
                         impassable, w);
    ++total.runs;
    addWork(total, run.stats);
    total.weight = w;
    bound = std::max(bound, run.stats.cost_bound);
    if (run.outcome.code != StatusCode::TIMEOUT || last)
      break;
  }
  total.cost_bound = run.outcome.ok() ? std::min(bound, run.plan.cost) : bound;
  total.seconds = since(t0);
  run.stats = total;
  if (run.outcome.code == StatusCode::TIMEOUT)
    run.outcome.message = "no plan within " + budget.describe() + " (" +
                          std::to_string(total.runs) + " runs, the last with weight " +
                          std::to_string(total.weight) + ")";
  else if (total.runs > 1)
    run.outcome.message += " (escalated: " + std::to_string(total.runs) + " runs, weight " +
                           std::to_string(total.weight) + ")";
  return run;
}

PlanResult AssemblyPlanner::extract(uint32_t goal_node, const SearchStats& stats) const
{
  PlanResult result;
  result.stats = stats;
  const AssemblyModel& model = graph_.model();
  const int n = graph_.components();
  const int k = model.approachCount();
  const int words = graph_.words();
  std::vector<uint32_t> chain;
  for (uint32_t i = goal_node; i != StateTable::NONE; i = nodes_[i].parent)
    chain.push_back(i);
  std::reverse(chain.begin(), chain.end());

  Plan& plan = result.plan;
  plan.graph = graphName(options_.graph);
  plan.cost_model = costs_.name();
  plan.seed = options_.seed;
  plan.goal_name = model.goal().name;
  plan.initial = installedList(states_.state(nodes_[chain[0]].state), n);
  const bool extended = options_.graph == GraphKind::EXTENDED;
  int position = nodes_[chain[0]].position;
  std::vector<Word> s(words);
  for (std::size_t i = 1; i < chain.size(); ++i)
  {
    const Node& prev = nodes_[chain[i - 1]];
    const Node& node = nodes_[chain[i]];
    std::copy(states_.state(prev.state), states_.state(prev.state) + words, s.begin());
    PlanStep step;
    step.component = node.component;
    step.component_id = model.component(node.component).id;
    step.approach = node.approach;
    step.from_position = position;
    step.robot_from = robotPose(position);
    step.storage = model.component(node.component).storage;
    step.approach_pose = model.component(node.component).approaches[node.approach];
    step.source = installedList(s.data(), n);
    setBit(s.data(), node.component);
    step.target = installedList(s.data(), n);
    clearBit(s.data(), node.component);
    fillStepParameters(step, model);
    if (extended)
    {
      // The evaluator caches, so this returns the evaluation the search used.
      applyEvaluation(step,
                      costs_.evaluate(query(s.data(), node.component, node.approach, position)));
      plan.cost += step.cost;
      position = node.component * k + node.approach;
    }
    else
    {
      step.cost = node.g - prev.g;  // optimistic until solveBase instantiates it
    }
    plan.steps.push_back(step);
  }
  result.outcome = Outcome::success("plan of " + std::to_string(plan.steps.size()) + " steps");
  return result;
}

}  // namespace asm_planner
