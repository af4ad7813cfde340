#include "asm_planner/search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <thread>
#include <unordered_map>

#include "asm_planner/dead_ends.h"
#include "search_internal.h"

namespace asm_planner
{
namespace
{
using Clock = std::chrono::steady_clock;

/// Parallel lazy evaluation: how many evaluated items at the top of the open list a batch may
/// look past for more unevaluated edges.
constexpr int BATCH_LOOKAHEAD = 8;

uint64_t mix(uint64_t x)
{
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

struct QueueItem
{
  double f;  ///< g + weight * h
  double g;
  uint64_t tie;
  uint32_t node;
  uint32_t seq;  ///< push number: its entry in the lower-bound heap
};

/// An entry of the lower-bound heap: unweighted f = g + h of the push `seq`.
struct BoundItem
{
  double f;
  uint32_t seq;
  bool operator>(const BoundItem& o) const { return f > o.f || (f == o.f && seq > o.seq); }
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

EdgeQuery AssemblyPlanner::query(const Word* source, int component, int approach,
                                 int position) const
{
  EdgeQuery q{source, component, approach, position};
  if (position == START_POSITION && options_.use_start_pose)
  {
    q.from_pose = &options_.start_pose;
    q.structure = options_.start_structure;
  }
  // learn() ignores the answers from a re-plan's start pose: no storage-emptied drive for them.
  q.lasting = options_.dead_ends && !q.from_pose;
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

PlanResult AssemblyPlanner::searchWeighted(const Word* initial, int start_position,
                                           const Budget& budget,
                                           const std::vector<ImpassableEdge>& impassable,
                                           double weight)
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
  expansions_.clear();
  expansion_order_.clear();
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

  // The lower bound on the optimum: the smallest g + h of the pushes still open (popped ones
  // are dropped lazily). Unevaluated edges count with their optimistic cost, so it stays a bound.
  std::priority_queue<BoundItem, std::vector<BoundItem>, std::greater<BoundItem>> bounds;
  std::vector<char> open_seq;
  auto push = [&](double g, double h, uint64_t tie, uint32_t node)
  {
    const uint32_t seq = static_cast<uint32_t>(open_seq.size());
    open_seq.push_back(1);
    open.push(QueueItem{g + weight * h, g, tie, node, seq});
    bounds.push(BoundItem{g + h, seq});
  };
  auto lower_bound = [&]()
  {
    while (!bounds.empty() && !open_seq[bounds.top().seq])
      bounds.pop();
    return bounds.empty() ? std::numeric_limits<double>::infinity() : bounds.top().f;
  };
  stats.weight = weight;

  const uint32_t root_state = states_.intern(s.data());
  const double root_h = heuristic(s.data(), start_position);
  nodes_.push_back(Node{root_state, start_position, StateTable::NONE, -1, 0, 0.0, root_h, true});
  best[key(root_state, start_position)] = 0;
  push(0.0, root_h, 0, 0);
  const int batch_size = lazy && costs_.parallelSafe() ? std::max(1, options_.threads) : 1;
  std::vector<QueueItem> batch, skipped;
  std::vector<std::vector<Word>> batch_states;
  std::vector<EdgeCost> batch_costs;

  std::vector<int> addable;
  std::string last_reason;
  // The impassable edges' components: which ones cut the search off (the INFEASIBLE message).
  std::vector<int> impassable_by_component(graph_.model().size(), 0);
  // Lasting impassable installations: a node whose structure holds one for every approach of
  // a missing component can never reach the goal (premise in dead_ends.h).
  DeadEnds dead_ends(n, k, words);
  // Not from a re-plan's start pose: those evaluations see the structure where it stands now,
  // which need not be the placement every later one assumes.
  auto learn = [&](const Word* source, int c, int a, int from_position, const EdgeCost& e)
  {
    if (options_.dead_ends && e.lasting &&
        !(from_position == START_POSITION && options_.use_start_pose))
      dead_ends.add(source, c, a);
  };
  while (!open.empty())
  {
    const QueueItem item = open.top();
    open.pop();
    open_seq[item.seq] = 0;
    Node node = nodes_[item.node];
    // The clock at every pop: one lazy pop may run a motion evaluation of a second (a drive
    // that RRTConnect cannot find): checking every 64th overran a re-plan's 30 s by 30 s more.
    if (since(t0) > budget.seconds ||
        static_cast<double>(stats.edges_evaluated) >= budget.evaluations)
    {
      open_seq[item.seq] = 1;  // not processed: its g + h still bounds the optimum
      stats.cost_bound = lower_bound();
      if (!std::isfinite(stats.cost_bound))
        stats.cost_bound = 0.0;
      result.outcome = Outcome::failure(StatusCode::TIMEOUT,
                                        "no plan within " + budget.describe() + " after " +
                                            std::to_string(stats.expansions) + " expansions");
      stats.seconds = since(t0);
      return result;
    }
    if (extended && options_.dead_ends && dead_ends.deadComponent(states_.state(node.state)) >= 0)
    {
      ++stats.dead_ends;
      continue;
    }
    if (!node.evaluated)
    {
      // Lazy: the search wants this edge now; evaluate it (with the next unevaluated edges at
      // the top of the open list when evaluations run in parallel) and re-queue with the true
      // cost. The batch depends only on the queue, so the plan does not depend on timing.
      batch.assign(1, item);
      skipped.clear();
      while (static_cast<int>(batch.size()) < batch_size && !open.empty() &&
             static_cast<int>(skipped.size()) < BATCH_LOOKAHEAD)
      {
        const QueueItem next = open.top();
        open.pop();
        (nodes_[next.node].evaluated ? skipped : batch).push_back(next);
      }
      for (const QueueItem& q : skipped)
        open.push(q);  // same item, same seq: still open
      for (const QueueItem& q : batch)
        open_seq[q.seq] = 0;
      batch_states.resize(batch.size());
      batch_costs.assign(batch.size(), EdgeCost());
      for (std::size_t b = 0; b < batch.size(); ++b)
      {
        const Node& parent = nodes_[nodes_[batch[b].node].parent];
        batch_states[b].assign(states_.state(parent.state), states_.state(parent.state) + words);
      }
      auto evaluate_one = [&](std::size_t b)
      {
        const Node& child = nodes_[batch[b].node];
        batch_costs[b] = costs_.evaluate(query(batch_states[b].data(), child.component,
                                               child.approach, nodes_[child.parent].position));
      };
      std::vector<std::thread> workers;
      for (std::size_t b = 1; b < batch.size(); ++b)
        workers.emplace_back(evaluate_one, b);
      evaluate_one(0);
      for (std::thread& w : workers)
        w.join();
      for (std::size_t b = 0; b < batch.size(); ++b)
      {
        const EdgeCost& e = batch_costs[b];
        const uint32_t idx = batch[b].node;
        const Node& child = nodes_[idx];
        ++stats.edges_evaluated;
        if (!e.feasible)
        {
          ++stats.edges_impassable;
          ++impassable_by_component[child.component];
          last_reason = e.reason;
          learn(batch_states[b].data(), child.component, child.approach,
                nodes_[child.parent].position, e);
          continue;
        }
        const double g = nodes_[child.parent].g + e.cost;
        const uint64_t child_key = key(child.state, child.position);
        auto it = best.find(child_key);
        if (it != best.end() && nodes_[it->second].g <= g)
          continue;
        nodes_[idx].g = g;
        nodes_[idx].evaluated = true;
        best[child_key] = idx;
        push(g, child.h, batch[b].tie, idx);
      }
      continue;
    }
    const uint64_t node_key = key(node.state, node.position);
    auto bit = best.find(node_key);
    if (bit == best.end() || bit->second != item.node)
      continue;  // superseded by a cheaper evaluated path
    std::copy(states_.state(node.state), states_.state(node.state) + words, s.begin());
    if (graph_.isGoal(s.data()))
    {
      stats.cost_bound = std::min(node.g, lower_bound());
      stats.seconds = since(t0);
      PlanResult done = extract(item.node, stats);
      done.plan.search = extended ? modeName(options_.mode) : "iterative";
      if (extended && !optimistic_)
        done.plan.search = "eager";
      return done;
    }
    ++stats.expansions;
    graph_.addable(s.data(), addable);
    // Many missing components: solve this node's retrieve assignment once; its children's
    // heuristics follow from its optimal dual in O(m) each.
    const Expansion* expansion = extended ? expand(item.node, s.data(), node.position) : nullptr;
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
          {
            ++stats.edges_impassable;
            ++impassable_by_component[c];
            learn(s.data(), c, a, node.position, e);
          }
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
        const double h = expansion ? childHeuristic(*expansion, t.data(), c, child_pos)
                                   : heuristic(t.data(), child_pos);
        const double g = node.g + cost;
        auto it = best.find(key(child_state, child_pos));
        if (it != best.end() && nodes_[it->second].g <= g)
          continue;  // an evaluated path is already as cheap as this one could be
        const bool evaluated = !lazy;
        const uint32_t idx = static_cast<uint32_t>(nodes_.size());
        nodes_.push_back(Node{child_state, child_pos, item.node, c, a, g, h, evaluated});
        if (evaluated)
          best[key(child_state, child_pos)] = idx;
        ++stats.generated;
        push(g, h, tie_of(child_state, child_pos), idx);
      }
    }
  }
  stats.seconds = since(t0);
  std::string msg = "no feasible assembly sequence: " +
                    impassableSummary(graph_.model(), stats.edges_impassable, stats.edges_evaluated,
                                      impassable_by_component);
  if (!last_reason.empty())
    msg += " (last: " + last_reason + ")";
  if (stats.dead_ends > 0)
    msg += "; " + std::to_string(stats.dead_ends) +
           " states dropped as dead ends (a missing component impassable for good)";
  result.outcome = Outcome::failure(StatusCode::INFEASIBLE, msg);
  return result;
}

}  // namespace asm_planner
