#include "asm_planner/plan_validator.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace asm_planner
{
namespace
{
Outcome bad(std::size_t step, const std::string& what)
{
  return Outcome::failure(StatusCode::INVALID_REQUEST,
                          "step " + std::to_string(step + 1) + ": " + what);
}
}  // namespace

Outcome validatePlan(const AssemblyGraph& graph, const Plan& plan)
{
  const AssemblyModel& model = graph.model();
  const int n = graph.components();
  std::set<int> current;
  for (int c : plan.initial)
  {
    if (c < 0 || c >= n || !current.insert(c).second)
      return Outcome::failure(StatusCode::INVALID_REQUEST, "initial state names a bad or repeated component");
  }
  std::vector<Word> s(graph.words(), 0);
  for (int c : current)
    setBit(s.data(), c);
  if (!graph.isValid(s.data()))
    return Outcome::failure(StatusCode::INVALID_REQUEST, "initial state is not a valid partial structure");

  for (std::size_t i = 0; i < plan.steps.size(); ++i)
  {
    const PlanStep& st = plan.steps[i];
    if (st.component < 0 || st.component >= n)
      return bad(i, "component index out of range");
    if (model.component(st.component).id != st.component_id)
      return bad(i, "component id '" + st.component_id + "' does not match index");
    if (std::set<int>(st.source.begin(), st.source.end()) != current ||
        st.source.size() != current.size())
      return bad(i, "source state is not the state the previous step left");
    if (current.count(st.component))
      return bad(i, "component " + st.component_id + " is already installed");
    std::set<int> next = current;
    next.insert(st.component);
    if (std::set<int>(st.target.begin(), st.target.end()) != next || st.target.size() != next.size())
      return bad(i, "target state is not the source plus " + st.component_id);
    if (!graph.canAdd(s.data(), st.component))
      return bad(i, "installing " + st.component_id +
                        " is not an allowed step (disconnected, or enclosed by a closed cell)");
    setBit(s.data(), st.component);
    if (!graph.isValid(s.data()))
      return bad(i, "state after installing " + st.component_id + " is not a valid partial structure");
    if (st.approach < 0 || st.approach >= model.approachCount())
      return bad(i, "approach index out of range");
    if (!std::isfinite(st.cost) || st.cost < 0)
      return bad(i, "cost is not a finite non-negative number");
    current = next;
  }
  if (!graph.isGoal(s.data()))
    return Outcome::failure(StatusCode::INVALID_REQUEST,
                            "the plan ends with " + std::to_string(current.size()) + " of " +
                                std::to_string(n) + " components installed, not the goal");
  return Outcome::success("plan valid");
}

}  // namespace asm_planner
