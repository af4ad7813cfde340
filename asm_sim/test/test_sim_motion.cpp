/// @file test_sim_motion.cpp
/// The base: path following with a real controller, drift, the collision look-ahead,
/// carrying, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "asm_planner/drive_planner.h"
#include "sim_fixture.h"

using namespace asm_sim;
using asm_sim::test::fromStart;
using asm_sim::test::loadScenario;

namespace
{
/// Steps a Goto and records the true poses.
std::vector<Pose2D> drive(SimWorld& sim, const GotoRequest& req, double max_time = 120.0)
{
  std::vector<Pose2D> trace{sim.truePose()};
  sim.startGoto(req);
  while (sim.behaviour().running() && sim.time() < max_time + 1000)
  {
    sim.step(0.05);
    trace.push_back(sim.truePose());
  }
  return trace;
}
}  // namespace

TEST(SimMotion, DrivesToWaypointAndCutsTheCorner)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  // The drives of these tests start at the goal's robot start, facing east (+x).
  const Pose2D start = sim.model().goal().manipulator.start;
  ASSERT_NEAR(sim.truePose().x, start.x, 1e-9);
  ASSERT_NEAR(sim.truePose().y, start.y, 1e-9);
  ASSERT_NEAR(std::remainder(start.yaw, 2 * M_PI), 0.0, 1e-9);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 1.35, 0.0, 0.0), fromStart(sim, 2.35, 1.0, M_PI / 4),
                   fromStart(sim, 2.35, 2.7, M_PI / 2)};
  const Pose2D goal = req.waypoints.back();
  const auto trace = drive(sim, req);
  ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
  EXPECT_NEAR(sim.truePose().x, goal.x, 0.05);
  EXPECT_NEAR(sim.truePose().y, goal.y, 0.05);
  EXPECT_NEAR(sim.truePose().yaw, M_PI / 2, 0.06);
  EXPECT_DOUBLE_EQ(sim.behaviour().progress, 1.0);
  // A skid-steer base cannot take the holonomic corners: pure pursuit rounds them.
  std::vector<Pose2D> polyline{start};
  polyline.insert(polyline.end(), req.waypoints.begin(), req.waypoints.end());
  const double deviation = test::maxDeviation(trace, polyline);
  EXPECT_GT(deviation, 0.03);
  EXPECT_LT(deviation, 0.3);
  // Ideal wheels: odometry is the truth.
  EXPECT_NEAR(sim.odomPose().x, sim.truePose().x, 1e-9);
}

TEST(SimMotion, DrivesToTheGoalNotOnlyIntoItsTolerance)
{
  // Campaign run 43: a drive ended with a turn in place and 5 cm backed towards a docking start;
  // the base stopped as soon as it was within the 5 cm position tolerance, backed almost none
  // of it, and the next drive docked from there, skewed, and swung its beam into the
  // structure. The base drives on to within goal_reach (1 cm).
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 0.6, 0.0, 0.0), fromStart(sim, 0.6, 0.0, M_PI / 2),
                   fromStart(sim, 0.6, -0.06, M_PI / 2 + 0.06)};
  ASSERT_GT(0.06, req.position_tolerance);
  drive(sim, req);
  ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
  const Pose2D& goal = req.waypoints.back();
  EXPECT_LT(std::hypot(sim.truePose().x - goal.x, sim.truePose().y - goal.y), 0.012);
  EXPECT_NEAR(std::remainder(sim.truePose().yaw - goal.yaw, 2 * M_PI), 0.0, 0.05);
  // A plain drive too, not stopped while braking into the tolerance.
  SimWorld plain(loadScenario("single_square"), test::idealConfig(), 1);
  req.waypoints = {fromStart(plain, 1.5, 0.0, 0.0)};
  drive(plain, req);
  ASSERT_EQ(plain.behaviour().status, BehaviourStatus::SUCCEEDED) << plain.behaviour().message;
  EXPECT_LT(
      std::hypot(plain.truePose().x - req.waypoints[0].x, plain.truePose().y - req.waypoints[0].y),
      0.012);
}

TEST(SimMotion, StopsAndTurnsAtSharpCorners)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 1.85, 0.0, 0.0), fromStart(sim, 1.85, 2.7, M_PI / 2)};
  const auto trace = drive(sim, req);
  ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
  EXPECT_NEAR(sim.truePose().y, req.waypoints.back().y, 0.05);
  const std::vector<Pose2D> polyline{sim.model().goal().manipulator.start, req.waypoints[0],
                                     req.waypoints[1]};
  const double deviation = test::maxDeviation(trace, polyline);
  EXPECT_GT(deviation, 0.0);
  EXPECT_LT(deviation, 0.1);
}

TEST(SimMotion, SlipMakesOdometryDrift)
{
  SimWorld sim(loadScenario("single_square"), SimConfig(), 5);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 1.85, 0.0, 0.0), fromStart(sim, 1.85, 3.7, M_PI / 2),
                   fromStart(sim, -1.65, 3.7, M_PI)};
  drive(sim, req);
  ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
  EXPECT_NEAR(sim.odomPose().x, req.waypoints.back().x, 0.05);
  EXPECT_NEAR(sim.odomPose().y, req.waypoints.back().y, 0.05);
  const double drift =
      std::hypot(sim.odomPose().x - sim.truePose().x, sim.odomPose().y - sim.truePose().y);
  EXPECT_GT(drift, 0.005);
  EXPECT_LT(drift, 0.5);
}

TEST(SimMotion, TheLocaliserBoundsTheDrift)
{
  // A strong wheel bias; the same drive and seed with and without a fix every metre.
  double drift[2] = {0.0, 0.0};
  for (const int localised : {0, 1})
  {
    SimConfig cfg;
    cfg.slip_bias_std = 0.02;
    cfg.localise_every = localised ? 1.0 : 0.0;
    cfg.localise_std = 0.005;
    SimWorld sim(loadScenario("single_square"), cfg, 5);
    GotoRequest req;
    req.waypoints = {fromStart(sim, 1.85, 0.0, 0.0), fromStart(sim, 1.85, 3.7, M_PI / 2),
                     fromStart(sim, -1.65, 3.7, M_PI)};
    drive(sim, req);
    ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
    drift[localised] =
        std::hypot(sim.odomPose().x - sim.truePose().x, sim.odomPose().y - sim.truePose().y);
  }
  EXPECT_GT(drift[0], 0.1);
  EXPECT_LT(drift[1], 0.05);
}

TEST(SimMotion, TheLocalisersFixIsWeighedAgainstTheBelief)
{
  // Campaign run 43: an Align left the belief within millimetres, and the localiser's fix 0.4 m
  // later replaced it with one 2.6 cm off; the turn next to the structure then swung the carried
  // beam into it. The fix is weighed against the belief by their errors: without slip the belief
  // is exact, and fixes of 10 cm noise every 0.3 m move it by millimetres (the belief's error
  // as the filter models it grows by drift_per_m, so later fixes count for a little more).
  SimConfig cfg = test::idealConfig();
  cfg.localise_every = 0.3;
  cfg.localise_std = 0.1;
  SimWorld sim(loadScenario("single_square"), cfg, 5);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 1.85, 0.0, 0.0)};
  sim.startGoto(req);
  double worst = 0.0;
  while (sim.behaviour().running() && sim.time() < 60.0)
  {
    sim.step(0.05);
    worst = std::max(worst, std::hypot(sim.odomPose().x - sim.truePose().x,
                                       sim.odomPose().y - sim.truePose().y));
  }
  ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
  EXPECT_LT(worst, 0.01);
}

TEST(SimMotion, ReversesOnBackOutSegments)
{
  const SimConfig cfg = test::idealConfig();
  // Behind the robot, facing the same way: it backs up when the segment is short enough and
  // turns round (and back at the goal) when it is longer than max_reverse.
  for (const double back : {0.8 * cfg.max_reverse, cfg.max_reverse + 0.15})
  {
    SimWorld sim(loadScenario("single_square"), cfg, 1);
    GotoRequest req;
    req.waypoints = {fromStart(sim, -back, 0.0, 0.0)};
    const auto trace = drive(sim, req);
    ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
    EXPECT_NEAR(sim.truePose().x, req.waypoints[0].x, 0.05);
    EXPECT_NEAR(std::remainder(sim.truePose().yaw, 2 * M_PI), 0.0, 0.06);
    double turned = 0.0;
    for (const auto& p : trace)
      turned = std::max(turned, std::fabs(std::remainder(p.yaw, 2 * M_PI)));
    if (back <= cfg.max_reverse)
      EXPECT_LT(turned, 0.06) << "backed " << back << " m";
    else
      EXPECT_GT(turned, M_PI / 2) << "drove " << back << " m";
  }
}

TEST(SimMotion, AFirstWaypointWithinToleranceCountsAsReached)
{
  // The path starts 3 cm to the robot's left (within the 5 cm position tolerance) and goes on
  // straight ahead: the base drives ahead at once instead of first turning a quarter turn in
  // place towards a point next to it. Without rejoining (the loop's setting), so that the path
  // does start at that waypoint.
  SimConfig cfg = test::idealConfig();
  cfg.rejoin_distance = 0.0;
  SimWorld sim(loadScenario("single_square"), cfg, 1);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 0.0, 0.03, 0.0), fromStart(sim, 1.2, 0.03, 0.0)};
  ASSERT_LT(0.03, req.position_tolerance);
  const auto trace = drive(sim, req);
  ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
  EXPECT_NEAR(sim.truePose().x, req.waypoints.back().x, 0.05);
  double turned = 0.0;
  for (const auto& p : trace)
    turned = std::max(turned, std::fabs(std::remainder(p.yaw, 2 * M_PI)));
  EXPECT_LT(turned, 0.2);
}

namespace
{
/// The signed sum of the yaw changes along the trace (rad): the way the base turned.
double unwrappedTurn(const std::vector<Pose2D>& trace)
{
  double sum = 0.0;
  for (std::size_t k = 1; k < trace.size(); ++k)
    sum += std::remainder(trace[k].yaw - trace[k - 1].yaw, 2 * M_PI);
  return sum;
}
}  // namespace

TEST(SimMotion, TurnsInPlaceThroughTheWaypointYawsTheWayThePlannerTurned)
{
  // Facing east, turned to 2.0 rad and then on to 4.0 rad (= -2.28) at one place: the planner
  // turns counter-clockwise twice (each the shorter way), two thirds of a turn; the shorter way
  // straight to the last yaw is clockwise, through the side the planner never swept.
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 0.0, 0.0, 2.0), fromStart(sim, 0.0, 0.0, 4.0)};
  const auto trace = drive(sim, req);
  ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
  EXPECT_NEAR(std::remainder(sim.truePose().yaw - 4.0, 2 * M_PI), 0.0, 0.06);
  EXPECT_NEAR(unwrappedTurn(trace), 4.0, 0.1);
  // Turned the shorter way between the same yaws, it stays the shorter way.
  SimWorld short_sim(loadScenario("single_square"), test::idealConfig(), 1);
  req.waypoints = {fromStart(short_sim, 0.0, 0.0, -1.0), fromStart(short_sim, 0.0, 0.0, -2.28)};
  EXPECT_NEAR(unwrappedTurn(drive(short_sim, req)), -2.28, 0.1);
  // Two turns of 3.1 rad: the base goes on to the second one from within rotate_exit of the
  // first, up to 3.2 rad short of it, which is past half a turn: still counter-clockwise.
  SimWorld round_sim(loadScenario("single_square"), test::idealConfig(), 1);
  req.waypoints = {fromStart(round_sim, 0.0, 0.0, 3.1), fromStart(round_sim, 0.0, 0.0, 6.2)};
  EXPECT_NEAR(unwrappedTurn(drive(round_sim, req)), 6.2, 0.1);
}

TEST(SimMotion, TurnsNearlyHalfATurnThePlannersWayRound)
{
  // Campaign run 43 (anywhere re-plan): a drive west that ends facing east, the planner's turn
  // 3.137 rad clockwise from the drive's heading, 5 mrad short of half a turn. The base came to
  // the end a little off that heading, turned counter-clockwise, the shorter way from there,
  // and swung the carried by0_0 into bx0_0. Here the planner's way is counter-clockwise, 0.03
  // rad short of half a turn; the base starts 4 cm south of the first waypoint (within the
  // position tolerance) and drives the metre to the end 0.04 rad off the planner's heading,
  // from where the shorter way is clockwise.
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 1.0, 0.0, M_PI), fromStart(sim, 0.0, 0.0, -0.03)};
  Pose2D start = req.waypoints.front();
  start.y -= 0.04;
  sim.resetRobot(start);
  const auto trace = drive(sim, req);
  ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
  EXPECT_NEAR(std::remainder(sim.truePose().yaw + 0.03, 2 * M_PI), 0.0, 0.06);
  EXPECT_NEAR(unwrappedTurn(trace), M_PI - 0.03, 0.1);
  // The turn onto the drive's heading at its start, the planner's way from the first waypoint's
  // yaw clockwise, 0.03 rad short of half a turn, and the base 0.08 rad off that yaw.
  SimWorld leave_sim(loadScenario("single_square"), test::idealConfig(), 1);
  req.waypoints = {fromStart(leave_sim, 0.0, 0.0, -0.03), fromStart(leave_sim, -1.0, 0.0, M_PI)};
  Pose2D leave = req.waypoints.front();
  leave.yaw = 0.05;
  leave_sim.resetRobot(leave);
  const auto leave_trace = drive(leave_sim, req);
  ASSERT_EQ(leave_sim.behaviour().status, BehaviourStatus::SUCCEEDED)
      << leave_sim.behaviour().message;
  EXPECT_NEAR(unwrappedTurn(leave_trace), -M_PI - 0.05, 0.1);
}

TEST(SimMotion, ATurnInPlaceAFewCentimetresOffIsTurnedWhereTheBaseStands)
{
  // A Goto that only turns in place (every waypoint at one place, counter-clockwise from east
  // to 3.0 rad), the place 3 cm behind and 5 cm left of the base: past the 5 cm position
  // tolerance, as the Align after the previous Goto had found the base (campaign run 43).
  // Driving to the place first meant backing up to it, facing away from it: a clockwise turn
  // of a radian that swung the carried beam into the node beside it, where the planner had only
  // turned counter-clockwise. Within turn_rejoin the base turns where it stands, the planner's
  // way only; farther off it drives to the place first. With the loop's settings
  // (launch_scripts/config/sim_default.yaml).
  SimConfig cfg = test::idealConfig();
  cfg.rejoin_distance = 0.0;
  cfg.corner_angle = 0.2;
  cfg.stop_margin = 0.03;
  auto turn = [&](double dx, double dy)
  {
    SimWorld sim(loadScenario("single_square"), cfg, 1);
    GotoRequest req;
    req.waypoints = {fromStart(sim, dx, dy, 0.05), fromStart(sim, dx, dy, 1.19),
                     fromStart(sim, dx, dy, 3.0)};
    const auto trace = drive(sim, req);
    EXPECT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
    EXPECT_NEAR(std::remainder(sim.truePose().yaw - 3.0, 2 * M_PI), 0.0, 0.06);
    return trace;
  };
  const double off = std::hypot(0.03, 0.05);
  ASSERT_LT(GotoRequest().position_tolerance, off);
  ASSERT_LT(off, cfg.turn_rejoin);
  const auto trace = turn(-0.03, 0.05);
  double clockwise = 0.0, moved = 0.0;
  for (const auto& p : trace)
  {
    clockwise = std::min(clockwise, std::remainder(p.yaw - trace.front().yaw, 2 * M_PI));
    moved = std::max(moved, std::hypot(p.x - trace.front().x, p.y - trace.front().y));
  }
  EXPECT_GT(clockwise, -0.02);
  EXPECT_NEAR(unwrappedTurn(trace), 3.0, 0.1);
  EXPECT_LT(moved, 0.02);
  // A single waypoint there is the same turn (a Redock for its yaw).
  {
    SimWorld sim(loadScenario("single_square"), cfg, 1);
    GotoRequest req;
    req.waypoints = {fromStart(sim, -0.03, 0.05, 1.0)};
    const auto one = drive(sim, req);
    EXPECT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
    EXPECT_NEAR(unwrappedTurn(one), 1.0, 0.06);
    EXPECT_LT(std::hypot(one.back().x - one.front().x, one.back().y - one.front().y), 0.02);
  }
  // Past turn_rejoin the base goes to the place first.
  const double k = 1.5 * cfg.turn_rejoin / off;
  const auto far = turn(-0.03 * k, 0.05 * k);
  double far_moved = 0.0;
  for (const auto& p : far)
    far_moved = std::max(far_moved, std::hypot(p.x - far.front().x, p.y - far.front().y));
  EXPECT_GT(far_moved, 1.5 * cfg.turn_rejoin - GotoRequest().position_tolerance - 0.01);
}

TEST(SimMotion, BacksOffAPlaceWithTheYawThePlannerLeavesItWith)
{
  // Driven east to P, turned round at P (to -135 degrees, then to 180), then 30 cm north-east
  // facing west: the planner backs that segment out (both of its ends face away from it), with
  // the base facing south-west. The base must not take the first yaw at P (east) for the one
  // it leaves P with, and drive the segment forwards facing north-east, the beam it carries
  // swinging where the planner never checked it.
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 1.0, 0.0, 0.0), fromStart(sim, 1.0, 0.0, -0.75 * M_PI),
                   fromStart(sim, 1.0, 0.0, M_PI), fromStart(sim, 1.3, 0.3, M_PI)};
  const auto trace = drive(sim, req);
  ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
  EXPECT_NEAR(sim.truePose().x, req.waypoints.back().x, 0.05);
  EXPECT_NEAR(sim.truePose().y, req.waypoints.back().y, 0.05);
  double most_left = 0.0;  // the largest counter-clockwise yaw on the way
  for (const auto& p : trace)
    most_left = std::max(most_left, std::remainder(p.yaw, 2 * M_PI));
  EXPECT_LT(most_left, 0.2);
}

TEST(SimMotion, DecidesBackingOutOnThePlannersSegmentNotFromWhereTheBaseStands)
{
  // The path starts 3 cm to the robot's right, facing east like the robot, and backs 60 cm
  // west to a yaw a degree short of facing north: the planner backs that segment out (both
  // yaws face away from it). From where the base stands, 3 cm off, the end yaw faces the
  // segment by a few degrees: deciding there, the base would turn round and drive forwards.
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  const Pose2D start = sim.truePose();
  GotoRequest req;
  req.waypoints = {fromStart(sim, 0.0, -0.03, 0.0), fromStart(sim, -0.6, -0.03, -M_PI / 2 + 0.02)};
  ASSERT_TRUE(asm_planner::segmentMotion(req.waypoints[0], req.waypoints[1], 1.5).reverse);
  ASSERT_FALSE(asm_planner::segmentMotion(start, req.waypoints[1], 1.5).reverse);
  const auto trace = drive(sim, req);
  ASSERT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
  EXPECT_NEAR(sim.truePose().x, req.waypoints.back().x, 0.05);
  double turned = 0.0;  // on the way, before the turn at its end
  for (const auto& p : trace)
    if (p.x > start.x - 0.45)
      turned = std::max(turned, std::fabs(std::remainder(p.yaw, 2 * M_PI)));
  EXPECT_LT(turned, 0.3);
}

TEST(SimMotion, StopsBeforeAnObstacleAndReportsBlocked)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  sim.resetRobot(fromStart(sim, -1.15, 1.2, 0.0));
  asm_planner::ObstacleSpec box;
  box.id = "box";
  const Pose2D at = fromStart(sim, 1.45, 1.2, 0.0);
  box.center = {{at.x, at.y}};
  box.size = {{0.4, 0.4}};
  sim.addObstacle(box);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 2.45, 1.2, 0.0)};
  drive(sim, req);
  EXPECT_EQ(sim.behaviour().code, ResultCode::BLOCKED) << sim.behaviour().message;
  EXPECT_NE(sim.behaviour().message.find("obstacle box"), std::string::npos);
  const double front = sim.truePose().x + sim.model().goal().manipulator.footprint[0] / 2;
  const double face = at.x - box.size[0] / 2;
  EXPECT_LT(front, face);        // stopped before the box ...
  EXPECT_GT(front, face - 0.4);  // ... close to it
  EXPECT_TRUE(sim.robotContacts(sim.truePose()).empty());
  EXPECT_DOUBLE_EQ(sim.velocity().first, 0.0);
}

TEST(SimMotion, CarriedComponentCollidesAsPartOfTheRobot)
{
  auto goal = loadScenario("single_square");
  const Pose2D& start = goal.manipulator.start;
  const double standoff = goal.manipulator.approach_standoff;
  asm_planner::ObstacleSpec post;
  post.id = "post";
  post.center = {{start.x + 1.45, start.y + 1.4}};  // beside the base's path, in the carried beam's
  post.size = {{0.3, 0.3}};
  goal.environment.obstacles.push_back(post);
  for (bool carrying : {false, true})
  {
    SimWorld sim(goal, test::idealConfig(), 1);
    const int beam = sim.model().indexOf("bx0_0");
    if (carrying)
    {
      sim.resetRobot(sim.model().component(beam).pick);
      ManipulateRequest g;
      g.component = beam;
      sim.startManipulate(g);
      ASSERT_EQ(test::run(sim), ResultCode::SUCCESS) << sim.behaviour().message;
      EXPECT_EQ(sim.component(beam).location, ComponentLocation::CARRIED);
    }
    const Pose2D from = fromStart(sim, -0.65, 0.7, 0.0);
    sim.resetRobot(from);
    if (carrying)  // the beam is held across, one standoff ahead of the base
    {
      EXPECT_NEAR(sim.component(beam).pose.x, from.x + standoff, 1e-6);
      EXPECT_NEAR(sim.component(beam).pose.y, from.y, 1e-6);
      EXPECT_NEAR(std::fabs(std::remainder(sim.component(beam).pose.yaw, M_PI)), M_PI / 2, 1e-6);
    }
    GotoRequest req;
    req.waypoints = {fromStart(sim, 1.75, 0.7, 0.0)};
    drive(sim, req);
    if (carrying)
    {
      EXPECT_EQ(sim.behaviour().code, ResultCode::BLOCKED) << sim.behaviour().message;
      EXPECT_NE(sim.behaviour().message.find("obstacle post"), std::string::npos);
    }
    else
      EXPECT_EQ(sim.behaviour().code, ResultCode::SUCCESS) << sim.behaviour().message;
  }
}

TEST(SimMotion, SameSeedSameTrajectory)
{
  auto run_once = [](uint64_t seed)
  {
    SimWorld sim(loadScenario("single_square"), SimConfig(), seed);
    GotoRequest req;
    req.waypoints = {fromStart(sim, 1.85, 0.0, 0.0), fromStart(sim, 1.85, 3.7, M_PI / 2),
                     fromStart(sim, -1.65, 3.7, M_PI)};
    std::vector<Pose2D> trace = drive(sim, req);
    trace.push_back(sim.odomPose());
    return trace;
  };
  const auto a = run_once(42), b = run_once(42), c = run_once(43);
  ASSERT_EQ(a.size(), b.size());
  bool differs = a.size() != c.size();
  for (size_t i = 0; i < a.size(); ++i)
  {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].yaw, b[i].yaw);
    if (i < c.size() && (a[i].x != c[i].x || a[i].y != c[i].y))
      differs = true;
  }
  EXPECT_TRUE(differs);
}

TEST(SimMotion, TimeStepIsInjected)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  sim.step(0.1);
  sim.step(0.25);
  EXPECT_NEAR(sim.time(), 0.35, 1e-12);
  EXPECT_EQ(sim.stepCount(), 2);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 1.0, 0.0, 0.0)};
  sim.startGoto(req);
  sim.step(0.5);
  EXPECT_TRUE(sim.behaviour().running());
  EXPECT_GT(sim.behaviour().progress, 0.0);
  EXPECT_GT(sim.truePose().x, sim.model().goal().manipulator.start.x);
}

TEST(SimMotion, PreemptStopsTheBase)
{
  SimWorld sim(loadScenario("single_square"), test::idealConfig(), 1);
  GotoRequest req;
  req.waypoints = {fromStart(sim, 1.85, 0.0, 0.0)};
  sim.startGoto(req);
  sim.step(2.0);
  sim.preempt();
  EXPECT_EQ(sim.behaviour().code, ResultCode::PREEMPTED);
  sim.startGoto(req);
  sim.startAlign({{0, 1}, 2});  // replaces the running Goto
  EXPECT_EQ(sim.previousBehaviour().kind, BehaviourKind::GOTO);
  EXPECT_EQ(sim.previousBehaviour().code, ResultCode::PREEMPTED);
  EXPECT_EQ(sim.behaviour().kind, BehaviourKind::ALIGN);
  test::run(sim);
  EXPECT_DOUBLE_EQ(sim.velocity().first, 0.0);  // braked to a stop
  const double x = sim.truePose().x;
  sim.step(1.0);
  EXPECT_DOUBLE_EQ(sim.truePose().x, x);
}

TEST(SimMotion, TurnsInPlaceAtTheCornersOfATightDrive)
{
  // A lattice drive of campaign run 43 (anywhere re-plan) past the four squares' pillar: short
  // segments whose corners turn by 0.3-0.9 rad, which the planner checked as turns in place.
  // The loop's corner_angle (0.2) stops the base at each of them; it used to pursue the next
  // segment from there, and below rotate_threshold (0.6) that rounded the corner on an arc:
  // 8 cm off the path, which swung the carried beam into the pillar. Without slip the base now
  // stays within 1 cm of it.
  SimConfig cfg = test::idealConfig();
  cfg.rejoin_distance = 0.0;
  cfg.corner_angle = 0.2;
  cfg.stop_margin = 0.03;
  ASSERT_GT(cfg.rotate_threshold, 0.4);
  SimWorld sim(loadScenario("four_square_lattice"), cfg, 1);
  GotoRequest req;
  req.waypoints = {{6.02, 11.65, -0.7854}, {5.97, 11.7, -0.997}, {5.97, 11.7, -0.4636},
                   {6.02, 11.9, -0.4636},  {6.02, 11.9, 0.4636}, {6.22, 12.0, 0.4636},
                   {6.22, 12.0, 0.7854},   {6.82, 12.6, 1.4289}, {6.92, 13.3, 2.3562},
                   {6.72, 13.5, 2.6779},   {5.72, 14.0, 3.0828}};
  sim.resetRobot(req.waypoints.front());
  const auto trace = drive(sim, req);
  EXPECT_EQ(sim.behaviour().status, BehaviourStatus::SUCCEEDED) << sim.behaviour().message;
  EXPECT_LT(test::maxDeviation(trace, req.waypoints), 0.01);
}
