/// @file planner_node_fixture.h
/// The fixture of planner_node's rostest (test/planner_node.test): service clients of the node
/// under test and the checks its test files share.
#pragma once
#include <gtest/gtest.h>

#include <asm_msgs/GetGraphStats.h>
#include <asm_msgs/PlanAssembly.h>
#include <asm_msgs/RepairStep.h>
#include <asm_msgs/Replan.h>
#include <ros/ros.h>

#include <string>
#include <vector>

#include "asm_planner/goal_parser.h"
#include "asm_planner/outcome.h"

namespace planner_node_test
{
using OutcomeMsg = asm_msgs::Outcome;

inline const std::string SCENARIOS = ASM_PLANNER_SCENARIOS;
inline const std::string SINGLE = SCENARIOS + "/single_square.yaml";
inline const std::string FOUR = SCENARIOS + "/four_square_lattice.yaml";

/// The goal of a scenario file (a parse failure fails the test).
asm_planner::GoalSpec goalOf(const std::string& file);
/// Rebuilds the plan from the message alone (ids -> indices) and runs the core validator.
asm_planner::Outcome validateOverWire(const asm_msgs::AssemblyPlan& msg, const std::string& file);
/// Distance from `at` to the nearest place the robot must stand at or handle something (pick and
/// approach poses, storage slots, the installed structure's boxes).
double standingClearance(const geometry_msgs::Point& at,
                         const std::vector<asm_msgs::Component>& components);

/// Clients of the node's services (SetUp waits for them), and requests the tests repeat.
class PlannerNodeTest : public ::testing::Test
{
 protected:
  void SetUp() override
  {
    for (const char* s : {"plan", "repair", "replan", "graph_stats"})
      ASSERT_TRUE(
          ros::service::waitForService(std::string("/planner_node/") + s, ros::Duration(30)))
          << "planner_node/" << s << " is not advertised";
    plan_ = nh_.serviceClient<asm_msgs::PlanAssembly>("/planner_node/plan");
    repair_ = nh_.serviceClient<asm_msgs::RepairStep>("/planner_node/repair");
    replan_ = nh_.serviceClient<asm_msgs::Replan>("/planner_node/replan");
    stats_ = nh_.serviceClient<asm_msgs::GetGraphStats>("/planner_node/graph_stats");
  }

  asm_msgs::PlanAssembly::Response plan(const std::string& file, const std::string& cost = "",
                                        double time_limit = 30.0)
  {
    asm_msgs::PlanAssembly srv;
    srv.request.goal_file = file;
    srv.request.cost_model = cost;
    srv.request.time_limit = time_limit;
    EXPECT_TRUE(plan_.call(srv)) << "plan: the call itself failed";
    return srv.response;
  }

  asm_msgs::GetGraphStats::Response stats(const std::string& plan_id)
  {
    asm_msgs::GetGraphStats srv;
    srv.request.plan_id = plan_id;
    EXPECT_TRUE(stats_.call(srv));
    return srv.response;
  }

  /// The node answers a good request after a bad one.
  void expectAlive(const std::string& after)
  {
    asm_msgs::GetGraphStats srv;
    ASSERT_TRUE(stats_.call(srv)) << "node gone after " << after;
    EXPECT_EQ(srv.response.outcome.code, OutcomeMsg::SUCCESS)
        << after << ": " << srv.response.outcome.message;
  }

  /// plan -> repair -> replan on one goal.
  void roundTrip(const std::string& file, const std::string& cost);

  ros::NodeHandle nh_;
  ros::ServiceClient plan_, repair_, replan_, stats_;
};
}  // namespace planner_node_test
