// rostest of planner_node (test/planner_node.test): plan -> repair -> replan round trips on the
// single square (proxy and motion) and the four-square lattice (proxy), every plan checked over
// the wire with the core validator; graph counts; plan files registered. Bad requests, markers
// and frames: test_planner_node_requests.cpp.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <string>

#include "asm_planner/plan_validator.h"
#include "asm_planner/search.h"
#include "planner_node_fixture.h"

using namespace asm_planner;

namespace planner_node_test
{
GoalSpec goalOf(const std::string& file)
{
  GoalParseResult r = parseGoalFile(file);
  EXPECT_TRUE(r.outcome.ok()) << r.outcome.message;
  return r.goal;
}

::asm_planner::Outcome validateOverWire(const asm_msgs::AssemblyPlan& msg, const std::string& file)
{
  const GoalSpec goal = goalOf(file);
  const AssemblyModel model(goal);
  const AssemblyGraph graph(model);  // the scenarios use the default rule (unreachable)
  auto indices = [&](const std::vector<std::string>& ids)
  {
    std::vector<int> out;
    for (const std::string& id : ids)
      out.push_back(model.indexOf(id));
    std::sort(out.begin(), out.end());
    return out;
  };
  Plan plan;
  plan.initial = indices(msg.initial);
  for (const asm_msgs::AssemblyStep& s : msg.steps)
  {
    PlanStep step;
    step.component = model.indexOf(s.component_id);
    step.component_id = s.component_id;
    step.source = indices(s.source);
    step.target = indices(s.target);
    plan.steps.push_back(step);
  }
  return validatePlan(graph, plan);
}

double standingClearance(const geometry_msgs::Point& at,
                         const std::vector<asm_msgs::Component>& components)
{
  double d = std::numeric_limits<double>::infinity();
  auto to = [&](const geometry_msgs::Pose& p)
  { return std::hypot(p.position.x - at.x, p.position.y - at.y); };
  for (const asm_msgs::Component& c : components)
  {
    d = std::min({d, to(c.pick), to(c.storage), to(c.pose) - std::max(c.size.x, c.size.y) / 2});
    for (const geometry_msgs::Pose& a : c.approaches)
      d = std::min(d, to(a));
  }
  return d;
}

void PlannerNodeTest::roundTrip(const std::string& file, const std::string& cost)
{
  const GoalSpec goal = goalOf(file);
  const AssemblyModel model(goal);
  const std::size_t n = static_cast<std::size_t>(model.size());

  // Plan.
  const asm_msgs::PlanAssembly::Response planned = plan(file, cost);
  ASSERT_EQ(planned.outcome.code, OutcomeMsg::SUCCESS) << planned.outcome.message;
  EXPECT_EQ(planned.outcome.name, "SUCCESS");
  const asm_msgs::AssemblyPlan& p = planned.plan;
  EXPECT_EQ(p.plan_id.rfind("plan_", 0), 0u) << p.plan_id;
  EXPECT_TRUE(p.parent_id.empty());
  EXPECT_EQ(p.header.frame_id, "world");
  EXPECT_EQ(p.cost_model, cost);
  ASSERT_EQ(p.steps.size(), n);
  EXPECT_GT(p.statistics.expansions, 0u);
  EXPECT_GT(p.cost, 0.0);
  const ::asm_planner::Outcome valid = validateOverWire(p, file);
  EXPECT_TRUE(valid.ok()) << valid.message;
  if (cost == "motion")
  {
    // The node keeps the evaluator: planning the same goal again reuses its evaluations.
    const asm_msgs::PlanAssembly::Response again = plan(file, cost);
    ASSERT_EQ(again.outcome.code, OutcomeMsg::SUCCESS) << again.outcome.message;
    EXPECT_NE(again.plan.plan_id, p.plan_id);
    EXPECT_GT(again.plan.statistics.edges_reused, 0u);
    EXPECT_LT(again.plan.statistics.edges_evaluated, p.statistics.edges_evaluated);
    EXPECT_NEAR(again.plan.cost, p.cost, 1e-9) << "same goal, same seed, same plan";
  }

  // Repair the first step with a long retrieve drive. For the motion model an obstacle is
  // observed on that drive, at a point well away from every pose the robot must stand at (pick
  // and approach poses) and from the structure, so that another path exists.
  const asm_msgs::GetGraphStats::Response components = stats(p.plan_id);
  ASSERT_EQ(components.components.size(), n);
  int k = -1;
  geometry_msgs::Point spot;
  double best = -1.0;
  for (std::size_t i = 1; i < p.steps.size(); ++i)
  {
    const asm_msgs::AssemblyStep& s = p.steps[i];
    if (s.drive_to_storage <= 3.0)
      continue;
    if (cost != "motion")
    {
      k = static_cast<int>(i);
      break;
    }
    for (std::size_t w = 0; w + 1 < s.retrieve_path.size(); ++w)
      for (int t = 1; t < 20; ++t)
      {
        const auto& a = s.retrieve_path[w].position;
        const auto& b = s.retrieve_path[w + 1].position;
        geometry_msgs::Point at;
        at.x = a.x + (b.x - a.x) * t / 20.0;
        at.y = a.y + (b.y - a.y) * t / 20.0;
        const double c = standingClearance(at, components.components);
        if (c > best)
        {
          best = c;
          spot = at;
          k = static_cast<int>(i);
        }
      }
  }
  ASSERT_GE(k, 0) << "no step with a long retrieve drive";
  const asm_msgs::AssemblyStep& failed = p.steps[k];
  asm_msgs::RepairStep repair;
  repair.request.plan_id = p.plan_id;
  repair.request.step = k;
  asm_msgs::FailureReport& f = repair.request.failure;
  f.subtask = asm_msgs::FailureReport::RETRIEVE_COMPONENT;
  f.behaviour = asm_msgs::FailureReport::GOTO;
  f.failure = "BLOCKED";
  f.robot_pose_known = true;
  f.robot_pose = failed.robot_from;
  if (cost == "motion")
  {
    asm_msgs::Obstacle o;
    o.id = "observed";
    o.pose.position = spot;
    o.pose.orientation.w = 1.0;
    o.size.x = o.size.y = 0.4;
    o.size.z = 1.0;
    f.obstacles.push_back(o);
  }
  {
    // A crane behaviour's failure is a request like any other (the executive sends its names).
    asm_msgs::RepairStep crane = repair;
    crane.request.failure.subtask = asm_msgs::FailureReport::REPOSITION_STRUCTURE;
    crane.request.failure.behaviour = "Reposition";
    crane.request.failure.failure = "REPOSITION_FAILED";
    crane.request.failure.obstacles.clear();
    ASSERT_TRUE(repair_.call(crane));
    EXPECT_NE(crane.response.outcome.code, OutcomeMsg::INVALID_REQUEST)
        << crane.response.outcome.message;
    crane.request.failure.behaviour = "Dance";
    ASSERT_TRUE(repair_.call(crane));
    EXPECT_EQ(crane.response.outcome.code, OutcomeMsg::INVALID_REQUEST);
    EXPECT_NE(crane.response.outcome.message.find("'Dance'"), std::string::npos)
        << crane.response.outcome.message;
  }
  ASSERT_TRUE(repair_.call(repair));
  const asm_msgs::RepairStep::Response& rr = repair.response;
  ASSERT_EQ(rr.outcome.code, OutcomeMsg::SUCCESS) << rr.outcome.message;
  EXPECT_NE(rr.plan.plan_id, p.plan_id) << "a repaired plan gets a new id";
  EXPECT_EQ(rr.plan.parent_id, p.plan_id);
  ASSERT_EQ(rr.plan.steps.size(), n);
  EXPECT_EQ(rr.plan.steps[k].component_id, failed.component_id);
  EXPECT_EQ(rr.plan.steps[k].target, failed.target) << "same end state";
  if (cost != "motion")
  {
    EXPECT_NE(rr.plan.steps[k].approach, failed.approach) << "another parameterisation";
  }
  else
  {
    // (The observed box invalidates every cached drive passing within 2.75 m of it, which on
    // the single square is nearly all of them; the re-plan below checks the reuse.)
    const std::vector<geometry_msgs::Pose>& path = rr.plan.steps[k].retrieve_path;
    for (std::size_t w = 0; w + 1 < path.size(); ++w)
      for (int t = 0; t <= 50; ++t)
      {
        const double x =
            path[w].position.x + (path[w + 1].position.x - path[w].position.x) * t / 50.0;
        const double y =
            path[w].position.y + (path[w + 1].position.y - path[w].position.y) * t / 50.0;
        EXPECT_FALSE(std::abs(x - spot.x) < 0.2 + 0.3 && std::abs(y - spot.y) < 0.2 + 0.3)
            << "the repaired drive keeps the robot centre off the observed box";
      }
  }
  const ::asm_planner::Outcome repaired_valid = validateOverWire(rr.plan, file);
  EXPECT_TRUE(repaired_valid.ok()) << repaired_valid.message;

  // Re-plan from before a step of the repaired plan, carrying its component, its edge
  // impassable.
  // (Not later than the middle: near the end one component is left, and with its used approach
  // impassable the other may be enclosed.)
  const int j = std::min<int>(k + 1, static_cast<int>(n) / 2);
  const asm_msgs::AssemblyStep& stop = rr.plan.steps[j];
  asm_msgs::Replan replan;
  replan.request.plan_id = rr.plan.plan_id;
  replan.request.installed = stop.source;
  replan.request.robot_pose_known = true;
  replan.request.robot_pose = components.components[stop.component].pick;
  replan.request.carried = stop.component_id;
  replan.request.braced = stop.brace.needed ? stop.brace.component_id : "";
  asm_msgs::ImpassableEdge edge;
  edge.state = stop.source;
  edge.component = stop.component_id;
  edge.approach = stop.approach;  // the other approach pose stays open
  replan.request.impassable.push_back(edge);
  replan.request.time_limit = 30.0;
  ASSERT_TRUE(replan_.call(replan));
  const asm_msgs::Replan::Response& rp = replan.response;
  ASSERT_EQ(rp.outcome.code, OutcomeMsg::SUCCESS) << rp.outcome.message;
  EXPECT_EQ(rp.plan.parent_id, rr.plan.plan_id);
  if (cost == "motion")
  {
    EXPECT_GT(rp.plan.statistics.edges_reused, 0u) << "the re-plan reuses cached evaluations";
  }
  ASSERT_FALSE(rp.plan.setup.empty());
  EXPECT_EQ(rp.plan.setup[0].type, asm_msgs::SetupTask::RETURN_COMPONENT);
  EXPECT_EQ(rp.plan.setup[0].component_id, stop.component_id);
  ASSERT_EQ(rp.safe_setup.size(), rp.plan.setup.size()) << "the setup alone, as the plan's";
  EXPECT_EQ(rp.safe_setup[0].path.size(), rp.plan.setup[0].path.size());
  EXPECT_EQ(std::set<std::string>(rp.plan.initial.begin(), rp.plan.initial.end()),
            std::set<std::string>(stop.source.begin(), stop.source.end()));
  ASSERT_EQ(rp.plan.steps.size(), n - j);
  EXPECT_FALSE(rp.plan.steps[0].component_id == stop.component_id &&
               rp.plan.steps[0].approach == stop.approach)
      << "the failed edge is impassable";
  const ::asm_planner::Outcome replanned_valid = validateOverWire(rp.plan, file);
  EXPECT_TRUE(replanned_valid.ok()) << replanned_valid.message;
  if (cost == "motion")
  {
    EXPECT_GT(rp.plan.statistics.edges_reused, 0u)
        << "the re-plan reuses the planning's evaluations";
  }

  // The same request, setup only: the same setup tasks, and no plan issued.
  asm_msgs::Replan setup = replan;
  setup.request.plan_id = rp.plan.plan_id;
  setup.request.setup_only = true;
  ASSERT_TRUE(replan_.call(setup));
  ASSERT_EQ(setup.response.outcome.code, OutcomeMsg::SUCCESS) << setup.response.outcome.message;
  EXPECT_TRUE(setup.response.plan.plan_id.empty()) << "setup only issues no plan";
  EXPECT_TRUE(setup.response.plan.steps.empty());
  ASSERT_EQ(setup.response.safe_setup.size(), rp.safe_setup.size());
  EXPECT_EQ(setup.response.safe_setup[0].type, asm_msgs::SetupTask::RETURN_COMPONENT);
  EXPECT_EQ(setup.response.safe_setup[0].component_id, stop.component_id);

  // The node kept every plan of this goal.
  const asm_msgs::GetGraphStats::Response after = stats(rp.plan.plan_id);
  const std::set<std::string> ids(after.plan_ids.begin(), after.plan_ids.end());
  for (const std::string& id : {p.plan_id, rr.plan.plan_id, rp.plan.plan_id})
    EXPECT_TRUE(ids.count(id)) << id << " forgotten";
}
}  // namespace planner_node_test

using namespace planner_node_test;

TEST_F(PlannerNodeTest, RoundTripSingleSquareProxy)
{
  roundTrip(SINGLE, "proxy");
}
TEST_F(PlannerNodeTest, RoundTripSingleSquareMotion)
{
  roundTrip(SINGLE, "motion");
}
TEST_F(PlannerNodeTest, RoundTripFourSquareLatticeProxy)
{
  roundTrip(FOUR, "proxy");
}

TEST_F(PlannerNodeTest, GraphStatsCountsTheGraphOfAPlan)
{
  const asm_msgs::PlanAssembly::Response r = plan(SINGLE, "proxy");
  ASSERT_EQ(r.outcome.code, OutcomeMsg::SUCCESS) << r.outcome.message;
  asm_msgs::GetGraphStats srv;
  srv.request.plan_id = r.plan.plan_id;
  srv.request.count = true;
  ASSERT_TRUE(stats_.call(srv));
  const asm_msgs::GetGraphStats::Response& st = srv.response;
  ASSERT_EQ(st.outcome.code, OutcomeMsg::SUCCESS) << st.outcome.message;
  EXPECT_EQ(st.goal_name, "single_square");
  EXPECT_EQ(st.cost_model, "proxy");
  ASSERT_EQ(st.components.size(), 8u);
  EXPECT_EQ(st.components[0].id, "n0_0");
  EXPECT_EQ(st.components[0].kind, asm_msgs::Component::NODE);
  EXPECT_EQ(st.components[4].kind, asm_msgs::Component::BEAM);
  EXPECT_EQ(st.components[4].ends.size(), 2u);
  EXPECT_EQ(st.components[0].approaches.size(), 2u);
  // The README's figures of the single square (K = 2).
  EXPECT_EQ(st.counts.vertices, 58u);
  EXPECT_EQ(st.counts.edges, 112u);
  EXPECT_DOUBLE_EQ(st.counts.traces, 512.0);
  EXPECT_EQ(st.counts.ext_vertices, 225u);
  EXPECT_EQ(st.counts.ext_edges, 784u);
  EXPECT_NE(std::find(st.plan_ids.begin(), st.plan_ids.end(), r.plan.plan_id), st.plan_ids.end());
}

TEST_F(PlannerNodeTest, RegistersAPlanFileInsteadOfSearching)
{
  // The single square planned by the core and written as `plan --out` writes it.
  const GoalSpec goal = goalOf(SINGLE);
  const AssemblyModel model(goal);
  const AssemblyGraph graph(model);
  GeometricProxyCost costs(model);
  AssemblyPlanner planner(graph, costs);
  SearchOptions o;
  o.seed = 3;
  planner.setup(o);
  const PlanResult made = planner.solve();
  ASSERT_TRUE(made.outcome.ok()) << made.outcome.message;
  const std::string dir = "/tmp/asm_plan_file_test_" + std::to_string(::getpid());
  auto write = [&](const std::string& name, const Plan& p)
  {
    const std::string path = dir + "_" + name + ".yaml";
    std::ofstream(path) << planToYaml(p, model);
    return path;
  };
  auto request = [&](const std::string& file, const std::string& cost)
  {
    asm_msgs::PlanAssembly srv;
    srv.request.goal_file = SINGLE;
    srv.request.cost_model = cost;
    srv.request.time_limit = 10.0;
    srv.request.plan_file = file;
    EXPECT_TRUE(plan_.call(srv));
    return srv.response;
  };
  const std::string good = write("good", made.plan);
  const asm_msgs::PlanAssembly::Response r = request(good, "proxy");
  ASSERT_EQ(r.outcome.code, OutcomeMsg::SUCCESS) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("registered the plan file " + good), std::string::npos)
      << r.outcome.message;
  ASSERT_EQ(r.plan.steps.size(), made.plan.steps.size());
  for (std::size_t i = 0; i < made.plan.steps.size(); ++i)
    EXPECT_EQ(r.plan.steps[i].component_id, made.plan.steps[i].component_id) << i;
  EXPECT_NEAR(r.plan.cost, made.plan.cost, 1e-6);
  EXPECT_EQ(r.plan.statistics.edges_evaluated, 0u) << "nothing searched";
  EXPECT_TRUE(validateOverWire(r.plan, SINGLE).ok());
  // Repairs work from it as from a plan of the node's own.
  asm_msgs::RepairStep repair;
  repair.request.plan_id = r.plan.plan_id;
  repair.request.step = 2;
  repair.request.failure.subtask = asm_msgs::FailureReport::RETRIEVE_COMPONENT;
  repair.request.failure.behaviour = asm_msgs::FailureReport::GOTO;
  repair.request.failure.failure = "BLOCKED";
  ASSERT_TRUE(repair_.call(repair));
  EXPECT_TRUE(repair.response.outcome.code == OutcomeMsg::SUCCESS ||
              repair.response.outcome.code == OutcomeMsg::NO_REPAIR)
      << repair.response.outcome.message;

  // Refused, naming the file: another cost model, a step dropped, a missing file, another
  // goal's plan.
  const asm_msgs::PlanAssembly::Response other_cost = request(good, "motion");
  EXPECT_EQ(other_cost.outcome.code, OutcomeMsg::INVALID_REQUEST);
  EXPECT_NE(other_cost.outcome.message.find("proxy cost model"), std::string::npos)
      << other_cost.outcome.message;
  Plan gap = made.plan;
  gap.steps.erase(gap.steps.begin() + 3);
  const std::string gapped = write("gap", gap);
  const asm_msgs::PlanAssembly::Response g = request(gapped, "proxy");
  EXPECT_EQ(g.outcome.code, OutcomeMsg::INVALID_REQUEST);
  EXPECT_NE(g.outcome.message.find(gapped), std::string::npos) << g.outcome.message;
  const asm_msgs::PlanAssembly::Response missing = request(dir + "_none.yaml", "proxy");
  EXPECT_EQ(missing.outcome.code, OutcomeMsg::INVALID_REQUEST);
  EXPECT_NE(missing.outcome.message.find(dir + "_none.yaml"), std::string::npos)
      << missing.outcome.message;
  Plan named = made.plan;  // evaluations are the motion evaluator's
  named.evaluations = "plan.evaluations";
  const std::string with = write("named", named);
  const asm_msgs::PlanAssembly::Response e = request(with, "proxy");
  EXPECT_EQ(e.outcome.code, OutcomeMsg::INVALID_REQUEST);
  EXPECT_NE(e.outcome.message.find("only the motion cost model"), std::string::npos)
      << e.outcome.message;
  asm_msgs::PlanAssembly four;
  four.request.goal_file = FOUR;
  four.request.cost_model = "proxy";
  four.request.time_limit = 10.0;
  four.request.plan_file = good;
  ASSERT_TRUE(plan_.call(four));
  EXPECT_EQ(four.response.outcome.code, OutcomeMsg::INVALID_REQUEST)
      << four.response.outcome.message;
  expectAlive("plan files");
  for (const std::string& f : {good, gapped, with})
    std::remove(f.c_str());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_planner_node");
  ros::NodeHandle nh;  // keeps the node up for every test
  return RUN_ALL_TESTS();
}
