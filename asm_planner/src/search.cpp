#include "asm_planner/search.h"

#include "asm_planner/assignment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

namespace asm_planner
{
namespace
{
using Clock = std::chrono::steady_clock;

/// Most missing components for which the heuristic solves the assignment (O(m^3)).
constexpr int ASSIGNMENT_LIMIT = 48;
/// Assignment cost of a component retrieved from its own approach pose: never chosen.
constexpr double FORBIDDEN = 1e9;

std::vector<int> installedList(const Word* s, int n)
{
  std::vector<int> out;
  for (int i = 0; i < n; ++i)
    if (testBit(s, i))
      out.push_back(i);
  return out;
}

uint64_t mix(uint64_t x)
{
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

struct QueueItem
{
  double f;
  double g;
  uint64_t tie;
  uint32_t node;
};

struct WorseFirst
{
  bool operator()(const QueueItem& a, const QueueItem& b) const
  {
    if (a.f != b.f)
      return a.f > b.f;
    if (a.g != b.g)
      return a.g < b.g;  // deeper first among equal f
    if (a.tie != b.tie)
      return a.tie > b.tie;
    return a.node > b.node;
  }
};

double since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

const char* graphName(GraphKind kind)
{
  return kind == GraphKind::BASE ? "base" : "extended";
}

const char* modeName(SearchMode mode)
{
  return mode == SearchMode::LAZY ? "lazy" : "eager";
}

void applyEvaluation(PlanStep& step, const EdgeCost& e)
{
  step.cost = e.cost;
  step.drive_to_storage = e.drive_to_storage;
  step.drive_to_install = e.drive_to_install;
  step.manipulation = e.manipulation;
  step.clearance = e.clearance;
  step.retrieve_path = e.retrieve_path;
  step.install_path = e.install_path;
  step.brace = e.brace;
  step.reposition = e.reposition;
}

AssemblyPlanner::AssemblyPlanner(const AssemblyGraph& graph, EdgeCostModel& costs,
                                 EdgeCostModel* optimistic)
    : graph_(graph), costs_(costs), optimistic_(optimistic), states_(graph.components())
{
  prepareHeuristic();
}

void AssemblyPlanner::setup(const SearchOptions& options)
{
  options_ = options;
  prepareHeuristic();
}

void AssemblyPlanner::clear()
{
  states_.clear();
  nodes_.clear();
}

void AssemblyPlanner::prepareHeuristic()
{
  const int n = graph_.components();
  const int k = graph_.model().approachCount();
  predecessors_.assign(n, {});
  for (int c = 0; c < n; ++c)
  {
    for (int p = 0; p < n * k; ++p)
      if (p / k != c)
        predecessors_[c].emplace_back(costs_.retrieveLowerBound(p, c), p);
    std::sort(predecessors_[c].begin(), predecessors_[c].end());
  }
  nearest_.assign(static_cast<std::size_t>(n) * n, 0.0);
  for (int from = 0; from < n; ++from)
    for (int c = 0; c < n; ++c)
    {
      double best = std::numeric_limits<double>::infinity();
      for (int a = 0; a < k; ++a)
        best = std::min(best, costs_.retrieveLowerBound(from * k + a, c));
      nearest_[static_cast<std::size_t>(from) * n + c] = best;
    }
}

double AssemblyPlanner::heuristic(const Word* state, int position) const
{
  if (!options_.use_heuristic)
    return 0.0;
  const int n = graph_.components();
  const int k = graph_.model().approachCount();
  thread_local std::vector<int> missing;
  missing.clear();
  double h = 0.0;
  for (int c = 0; c < n; ++c)
  {
    if (testBit(state, c))
      continue;
    missing.push_back(c);
    h += position == ANY_POSITION ? costs_.lowerBound(c) : costs_.installLowerBound(c);
  }
  const int m = static_cast<int>(missing.size());
  if (position == ANY_POSITION || m == 0)
    return h;  // base graph: its edges cost their lower bounds, so this is exact
  h += costs_.stateLowerBound(state);
  if (m > ASSIGNMENT_LIMIT)
  {
    // Each missing component comes from the nearest place the robot can still stand.
    for (int c : missing)
    {
      double retrieve = retrieveBound(position, c);
      for (const auto& [bound, p] : predecessors_[c])
      {
        if (bound >= retrieve)
          break;
        if (!testBit(state, p / k))
        {
          retrieve = bound;
          break;
        }
      }
      h += retrieve;
    }
    return h;
  }
  // Tighter: every missing component is retrieved from a different place — where the robot
  // stands now, or an approach pose of another missing component (each used once): an
  // assignment. Rows: missing components and one free row; columns: the current position and
  // the missing components.
  const int size = m + 1;
  thread_local std::vector<double> cost;
  cost.assign(static_cast<std::size_t>(size) * size, 0.0);
  for (int r = 0; r < m; ++r)
  {
    const int c = missing[r];
    double* row = &cost[static_cast<std::size_t>(r) * size];
    row[0] = retrieveBound(position, c);
    for (int j = 0; j < m; ++j)
      row[j + 1] = j == r ? FORBIDDEN : nearest_[static_cast<std::size_t>(missing[j]) * n + c];
  }
  return h + minCostAssignment(cost, size);
}

EdgeQuery AssemblyPlanner::query(const Word* source, int component, int approach,
                                 int position) const
{
  EdgeQuery q{source, component, approach, position};
  if (position == START_POSITION && options_.use_start_pose)
    q.from_pose = &options_.start_pose;
  return q;
}

double AssemblyPlanner::retrieveBound(int position, int component) const
{
  if (position == START_POSITION && options_.use_start_pose)
    return costs_.retrieveLowerBoundFromPose(options_.start_pose, component);
  return costs_.retrieveLowerBound(position, component);
}

Pose2D AssemblyPlanner::robotPose(int position) const
{
  if (position == START_POSITION && options_.use_start_pose)
    return options_.start_pose;
  return positionPose(graph_.model(), position);
}

bool AssemblyPlanner::isImpassable(const Word* source, int component, int approach,
                                   const std::vector<ImpassableEdge>& impassable) const
{
  for (const ImpassableEdge& e : impassable)
  {
    if (e.component != component || (e.approach >= 0 && e.approach != approach))
      continue;
    if (static_cast<int>(e.state.size()) != popcount(source, graph_.words()))
      continue;
    bool same = true;
    for (int c : e.state)
      same = same && c >= 0 && c < graph_.components() && testBit(source, c);
    if (same)
      return true;
  }
  return false;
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
  if (options_.graph == GraphKind::BASE)
    return solveBase(s.data(), start_position);
  return search(s.data(), start_position, options_.time_limit, options_.impassable);
}

PlanResult AssemblyPlanner::solveBase(const Word* initial, int start_position)
{
  const auto t0 = Clock::now();
  const int words = graph_.words();
  const int k = graph_.model().approachCount();
  std::vector<ImpassableEdge> impassable = options_.impassable;
  SearchStats total;
  total.iterations = 0;
  std::string last_failure;
  while (total.iterations < options_.max_iterations)
  {
    ++total.iterations;
    const double left = options_.time_limit - since(t0);
    PlanResult candidate =
        left > 0 ? search(initial, ANY_POSITION, left, impassable) : PlanResult();
    if (left <= 0)
      candidate.outcome = Outcome::failure(StatusCode::TIMEOUT, "time limit reached");
    total.expansions += candidate.stats.expansions;
    total.generated += candidate.stats.generated;
    total.edges_evaluated += candidate.stats.edges_evaluated;
    total.edges_impassable += candidate.stats.edges_impassable;
    if (!candidate.outcome.ok())
    {
      candidate.stats = total;
      candidate.stats.seconds = since(t0);
      if (candidate.outcome.code == StatusCode::INFEASIBLE && !last_failure.empty())
        candidate.outcome.message += "; last instantiation failure: " + last_failure;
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
  result.outcome =
      Outcome::failure(StatusCode::INFEASIBLE, "no candidate sequence instantiated in " +
                                                   std::to_string(total.iterations) +
                                                   " iterations (last: " + last_failure + ")");
  return result;
}

PlanResult AssemblyPlanner::search(const Word* initial, int start_position, double time_limit,
                                   const std::vector<ImpassableEdge>& impassable)
{
  const auto t0 = Clock::now();
  PlanResult result;
  const int words = graph_.words();
  const int n = graph_.components();
  const int k = graph_.model().approachCount();
  const bool extended = options_.graph == GraphKind::EXTENDED;
  // BASE searches rank candidates by the components' lower bounds only; LAZY defers the real
  // evaluation to when an edge's target is popped.
  const bool lazy = extended && options_.mode == SearchMode::LAZY && optimistic_;
  EdgeCostModel* generate_model = lazy ? optimistic_ : &costs_;
  if (!extended)
    start_position = ANY_POSITION;

  clear();
  std::vector<Word> s(initial, initial + words), t(words, 0);
  SearchStats& stats = result.stats;
  const uint64_t positions = static_cast<uint64_t>(n) * k + 2;
  auto key = [&](uint32_t state, int position)
  { return static_cast<uint64_t>(state) * positions + static_cast<uint64_t>(position + 2); };
  // best[key]: the node holding the cheapest *evaluated* path to a vertex found so far.
  std::unordered_map<uint64_t, uint32_t> best;
  std::priority_queue<QueueItem, std::vector<QueueItem>, WorseFirst> open;
  auto tie_of = [&](uint32_t state, int position)
  {
    return mix(options_.seed * 0x9e3779b97f4a7c15ull ^ mix(state + 1) ^
               static_cast<uint64_t>(position + 2));
  };

  const uint32_t root_state = states_.intern(s.data());
  nodes_.push_back(Node{root_state, start_position, StateTable::NONE, -1, 0, 0.0, true});
  best[key(root_state, start_position)] = 0;
  open.push(QueueItem{heuristic(s.data(), start_position), 0.0, 0, 0});

  std::vector<int> addable;
  std::string last_reason;
  uint64_t pops = 0;
  while (!open.empty())
  {
    const QueueItem item = open.top();
    open.pop();
    Node node = nodes_[item.node];
    if ((++pops & 63) == 0 && since(t0) > time_limit)
    {
      result.outcome = Outcome::failure(
          StatusCode::TIMEOUT, "no plan within the time limit of " + std::to_string(time_limit) +
                                   " s after " + std::to_string(stats.expansions) + " expansions");
      stats.seconds = since(t0);
      return result;
    }
    const uint64_t node_key = key(node.state, node.position);
    if (!node.evaluated)
    {
      // Lazy: the search wants this edge now; evaluate it and re-queue with its true cost.
      const Node& parent = nodes_[node.parent];
      std::copy(states_.state(parent.state), states_.state(parent.state) + words, s.begin());
      const EdgeCost e =
          costs_.evaluate(query(s.data(), node.component, node.approach, parent.position));
      ++stats.edges_evaluated;
      if (!e.feasible)
      {
        ++stats.edges_impassable;
        last_reason = e.reason;
        continue;
      }
      const double g = parent.g + e.cost;
      auto it = best.find(node_key);
      if (it != best.end() && nodes_[it->second].g <= g)
        continue;
      nodes_[item.node].g = g;
      nodes_[item.node].evaluated = true;
      best[node_key] = item.node;
      std::copy(states_.state(node.state), states_.state(node.state) + words, t.begin());
      open.push(QueueItem{g + heuristic(t.data(), node.position), g, item.tie, item.node});
      continue;
    }
    auto bit = best.find(node_key);
    if (bit == best.end() || bit->second != item.node)
      continue;  // superseded by a cheaper evaluated path
    std::copy(states_.state(node.state), states_.state(node.state) + words, s.begin());
    if (graph_.isGoal(s.data()))
    {
      stats.seconds = since(t0);
      PlanResult done = extract(item.node, stats);
      done.plan.search = extended ? modeName(options_.mode) : "iterative";
      if (extended && !optimistic_)
        done.plan.search = "eager";
      return done;
    }
    ++stats.expansions;
    graph_.addable(s.data(), addable);
    for (int c : addable)
    {
      // Base graph: one edge per component, costed symbolically (its lower bound: the base graph
      // knows nothing of robot positions or motions); extended: one edge per approach pose.
      std::vector<std::pair<int, double>> edges;
      if (!extended)
      {
        bool open_edge = false;
        for (int a = 0; a < k && !open_edge; ++a)
          open_edge = !isImpassable(s.data(), c, a, impassable);
        if (open_edge)
          edges.emplace_back(0, costs_.lowerBound(c));
      }
      for (int a = 0; a < k && extended; ++a)
      {
        if (isImpassable(s.data(), c, a, impassable))
          continue;
        const EdgeCost e = generate_model->evaluate(query(s.data(), c, a, node.position));
        if (!lazy)
          ++stats.edges_evaluated;
        if (!e.feasible)
        {
          if (!lazy)
            ++stats.edges_impassable;
          last_reason = e.reason;
        }
        else if (extended || edges.empty())
          edges.emplace_back(a, e.cost);
        else if (e.cost < edges.front().second)
          edges.front() = {a, e.cost};
      }
      if (edges.empty())
        continue;
      t = s;
      setBit(t.data(), c);
      const uint32_t child_state = states_.intern(t.data());
      for (const auto& [a, cost] : edges)
      {
        const int child_pos = extended ? c * k + a : ANY_POSITION;
        const double h = heuristic(t.data(), child_pos);
        const double g = node.g + cost;
        auto it = best.find(key(child_state, child_pos));
        if (it != best.end() && nodes_[it->second].g <= g)
          continue;  // an evaluated path is already as cheap as this one could be
        const bool evaluated = !lazy;
        const uint32_t idx = static_cast<uint32_t>(nodes_.size());
        nodes_.push_back(Node{child_state, child_pos, item.node, c, a, g, evaluated});
        if (evaluated)
          best[key(child_state, child_pos)] = idx;
        ++stats.generated;
        open.push(QueueItem{g + h, g, tie_of(child_state, child_pos), idx});
      }
    }
  }
  stats.seconds = since(t0);
  std::string msg = "no feasible assembly sequence: " + std::to_string(stats.edges_impassable) +
                    " of " + std::to_string(stats.edges_evaluated) + " evaluated edges impassable";
  if (!last_reason.empty())
    msg += " (last: " + last_reason + ")";
  result.outcome = Outcome::failure(StatusCode::INFEASIBLE, msg);
  return result;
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
