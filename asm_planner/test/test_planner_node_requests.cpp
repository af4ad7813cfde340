// rostest of planner_node (test/planner_node.test), continued: bad requests answered with
// typed outcomes while the node stays up; the latched markers and the static frames.
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "planner_node_fixture.h"

using namespace asm_planner;
using namespace planner_node_test;

TEST_F(PlannerNodeTest, BadRequestsGetTypedOutcomesAndTheNodeStaysUp)
{
  // Goals: missing file, malformed YAML, both given, a zero / negative / non-finite time limit.
  asm_msgs::PlanAssembly::Response r = plan("/nonexistent/goal.yaml");
  EXPECT_EQ(r.outcome.code, OutcomeMsg::INVALID_GOAL) << r.outcome.message;
  EXPECT_NE(r.outcome.message.find("/nonexistent/goal.yaml"), std::string::npos)
      << r.outcome.message;
  EXPECT_FALSE(r.goal_errors.empty());
  expectAlive("missing goal file");

  asm_msgs::PlanAssembly yaml;
  yaml.request.goal_yaml = "name: [oops";
  yaml.request.time_limit = 10.0;
  ASSERT_TRUE(plan_.call(yaml));
  EXPECT_EQ(yaml.response.outcome.code, OutcomeMsg::INVALID_GOAL) << yaml.response.outcome.message;
  EXPECT_NE(yaml.response.outcome.message.find("YAML"), std::string::npos)
      << yaml.response.outcome.message;
  yaml.request.goal_file = SINGLE;
  ASSERT_TRUE(plan_.call(yaml));
  EXPECT_EQ(yaml.response.outcome.code, OutcomeMsg::INVALID_REQUEST) << "goal_file and goal_yaml";
  expectAlive("malformed YAML");

  for (double limit : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), 1e9})
  {
    r = plan(SINGLE, "", limit);
    EXPECT_EQ(r.outcome.code, OutcomeMsg::INVALID_REQUEST)
        << "time_limit " << limit << ": " << r.outcome.message;
    EXPECT_TRUE(r.plan.plan_id.empty());
  }
  r = plan(SINGLE, "teleport");
  EXPECT_EQ(r.outcome.code, OutcomeMsg::INVALID_REQUEST) << r.outcome.message;
  expectAlive("zero time limit");

  // A good plan of the four-square lattice (the node's ~goal_file) to refer to.
  asm_msgs::PlanAssembly good;
  good.request.time_limit = 30.0;
  ASSERT_TRUE(plan_.call(good));
  ASSERT_EQ(good.response.outcome.code, OutcomeMsg::SUCCESS) << good.response.outcome.message;
  const asm_msgs::AssemblyPlan& p = good.response.plan;
  EXPECT_EQ(p.goal_name, "four_square_lattice");

  // Unknown plan ids.
  asm_msgs::RepairStep repair;
  repair.request.plan_id = "plan_999999";
  ASSERT_TRUE(repair_.call(repair));
  EXPECT_EQ(repair.response.outcome.code, OutcomeMsg::UNKNOWN_PLAN)
      << repair.response.outcome.message;
  asm_msgs::Replan replan;
  replan.request.plan_id = "no_such_plan";
  replan.request.time_limit = 10.0;
  ASSERT_TRUE(replan_.call(replan));
  EXPECT_EQ(replan.response.outcome.code, OutcomeMsg::UNKNOWN_PLAN)
      << replan.response.outcome.message;
  EXPECT_EQ(stats("no_such_plan").outcome.code, OutcomeMsg::UNKNOWN_PLAN);
  expectAlive("unknown plan id");

  // Step index out of range, bad failure reports.
  repair.request.plan_id = p.plan_id;
  for (int step : {static_cast<int>(p.steps.size()), -1, 1000000})
  {
    repair.request.step = step;
    ASSERT_TRUE(repair_.call(repair));
    EXPECT_EQ(repair.response.outcome.code, OutcomeMsg::INVALID_REQUEST) << "step " << step;
    EXPECT_NE(repair.response.outcome.message.find("out of range"), std::string::npos);
  }
  repair.request.step = 1;
  repair.request.failure.subtask = "Dance";
  ASSERT_TRUE(repair_.call(repair));
  EXPECT_EQ(repair.response.outcome.code, OutcomeMsg::INVALID_REQUEST)
      << repair.response.outcome.message;
  repair.request.failure.subtask = asm_msgs::FailureReport::RETRIEVE_COMPONENT;
  repair.request.failure.robot_pose_known = true;
  repair.request.failure.robot_pose.position.x = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(repair_.call(repair));
  EXPECT_EQ(repair.response.outcome.code, OutcomeMsg::INVALID_REQUEST)
      << repair.response.outcome.message;
  repair.request.failure.robot_pose_known = false;
  repair.request.failure.structure_offset.x = 2.0;  // past the crane's max_reposition
  ASSERT_TRUE(repair_.call(repair));
  EXPECT_EQ(repair.response.outcome.code, OutcomeMsg::INVALID_REQUEST)
      << repair.response.outcome.message;
  EXPECT_NE(repair.response.outcome.message.find("structure_offset"), std::string::npos)
      << repair.response.outcome.message;
  repair.request.failure.structure_offset.x = 0.0;
  repair.request.failure.subtask = asm_msgs::FailureReport::BRACE_STRUCTURE;
  ASSERT_TRUE(repair_.call(repair));
  EXPECT_EQ(repair.response.outcome.code, OutcomeMsg::NO_REPAIR) << repair.response.outcome.message;
  expectAlive("step out of range");

  // Re-plans from states that are not valid.
  replan.request.plan_id = p.plan_id;
  replan.request.installed = {"n0_0", "n2_2"};
  ASSERT_TRUE(replan_.call(replan));
  EXPECT_EQ(replan.response.outcome.code, OutcomeMsg::INVALID_REQUEST) << "disconnected state";
  EXPECT_NE(replan.response.outcome.message.find("not a valid partial structure"),
            std::string::npos)
      << replan.response.outcome.message;
  replan.request.installed = {"n0_0", "nowhere"};
  ASSERT_TRUE(replan_.call(replan));
  EXPECT_EQ(replan.response.outcome.code, OutcomeMsg::INVALID_REQUEST) << "unknown component";
  EXPECT_NE(replan.response.outcome.message.find("nowhere"), std::string::npos);
  expectAlive("invalid structure state");

  replan.request.installed = {"n0_0"};
  replan.request.carried = "n0_0";
  ASSERT_TRUE(replan_.call(replan));
  EXPECT_EQ(replan.response.outcome.code, OutcomeMsg::INVALID_REQUEST)
      << replan.response.outcome.message;
  EXPECT_NE(replan.response.outcome.message.find("already installed"), std::string::npos)
      << replan.response.outcome.message;
  expectAlive("carried component already installed");

  replan.request.carried = "";
  replan.request.time_limit = 0.0;
  ASSERT_TRUE(replan_.call(replan));
  EXPECT_EQ(replan.response.outcome.code, OutcomeMsg::INVALID_REQUEST)
      << "replan with time limit 0";
  replan.request.time_limit = 10.0;
  asm_msgs::Obstacle bad;
  bad.size.x = -1.0;
  replan.request.obstacles.push_back(bad);
  ASSERT_TRUE(replan_.call(replan));
  EXPECT_EQ(replan.response.outcome.code, OutcomeMsg::INVALID_REQUEST) << "negative obstacle size";
  replan.request.obstacles.clear();
  replan.request.structure_offset.y = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(replan_.call(replan));
  EXPECT_EQ(replan.response.outcome.code, OutcomeMsg::INVALID_REQUEST)
      << "structure offset not a number";
  EXPECT_NE(replan.response.outcome.message.find("structure_offset"), std::string::npos)
      << replan.response.outcome.message;
  replan.request.structure_offset.y = 0.01;  // within reach: planned round the moved structure
  ASSERT_TRUE(replan_.call(replan));
  EXPECT_EQ(replan.response.outcome.code, OutcomeMsg::SUCCESS) << replan.response.outcome.message;
  expectAlive("every bad request");
}

TEST_F(PlannerNodeTest, MarkersAndFramesArePublished)
{
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  const asm_msgs::PlanAssembly::Response r = plan(FOUR);
  ASSERT_EQ(r.outcome.code, OutcomeMsg::SUCCESS) << r.outcome.message;
  const GoalSpec goal = goalOf(FOUR);

  // The latched marker array of this plan.
  visualization_msgs::MarkerArray latest;
  bool got = false;
  ros::Subscriber sub = nh_.subscribe<visualization_msgs::MarkerArray>(
      "/planner_node/markers", 1,
      [&](const visualization_msgs::MarkerArray::ConstPtr& m)
      {
        latest = *m;
        got = true;
      });
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(15);
  while (ros::ok() && ros::WallTime::now() < deadline)
  {
    ros::spinOnce();
    if (got)
    {
      std::size_t steps = 0;
      for (const auto& m : latest.markers)
        steps += m.ns == "step_numbers";
      if (steps == r.plan.steps.size())
        break;
    }
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(got) << "no MarkerArray on /planner_node/markers";
  std::map<std::string, std::size_t> per_ns;
  for (const auto& m : latest.markers)
  {
    ++per_ns[m.ns];
    if (m.action == visualization_msgs::Marker::ADD)
    {
      EXPECT_EQ(m.header.frame_id, "world") << m.ns;
    }
  }
  EXPECT_EQ(latest.markers.front().action, visualization_msgs::Marker::DELETEALL);
  EXPECT_EQ(per_ns["room"], 5u) << "floor and four walls";
  EXPECT_EQ(per_ns["obstacles"], goal.environment.obstacles.size());
  EXPECT_EQ(per_ns["storage"], 1 + r.plan.steps.size()) << "area and one box per component";
  EXPECT_EQ(per_ns["structure"], r.plan.steps.size());
  EXPECT_EQ(per_ns["plan_paths"], 2 * r.plan.steps.size())
      << "retrieve and carrying drive per step";
  EXPECT_EQ(per_ns["step_numbers"], r.plan.steps.size());

  // Static frames of the planned goal.
  geometry_msgs::TransformStamped structure, storage;
  try
  {
    structure = buffer.lookupTransform("world", "structure", ros::Time(0), ros::Duration(10));
    storage = buffer.lookupTransform("world", "storage", ros::Time(0), ros::Duration(10));
  }
  catch (const tf2::TransformException& e)
  {
    FAIL() << e.what();
  }
  EXPECT_NEAR(structure.transform.translation.x, goal.placement.x, 1e-9);
  EXPECT_NEAR(structure.transform.translation.y, goal.placement.y, 1e-9);
  const auto& q = structure.transform.rotation;
  EXPECT_NEAR(std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)),
              goal.placement.yaw, 1e-9);
  EXPECT_NEAR(storage.transform.translation.x, goal.environment.storage.area.min[0], 1e-9);
  EXPECT_NEAR(storage.transform.translation.y, goal.environment.storage.area.min[1], 1e-9);
}
