/// @file test_fault_io.cpp
/// The ROS-free parts of the LCM fault channel and of sim_node's reports: Fault <-> LCM message,
/// validation, schedule files, inject_fault's arguments, outcome codes, the odometry frames.
#include <gtest/gtest.h>

#include <cmath>

#include "asm_planner/goal_parser.h"
#include "asm_sim/fault_schedule.h"
#include "asm_sim/sim_report.h"

using namespace asm_sim;

namespace
{
const std::string SCHEDULE = std::string(ASM_SIM_CONFIG) + "/faults_example.yaml";

bool parse(const std::string& text, std::vector<FaultCommand>& out, std::string& error)
{
  return parseFaultSchedule(text, "s.yaml", out, error);
}

std::string scheduleError(const std::string& text)
{
  std::vector<FaultCommand> out;
  std::string error;
  EXPECT_FALSE(parse(text, out, error)) << text;
  return error;
}

std::string argsError(const std::vector<std::string>& args)
{
  InjectOptions o;
  std::string error;
  EXPECT_FALSE(parseInjectArgs(args, o, error));
  return error;
}
}  // namespace

TEST(FaultIo, EveryTypeRoundTripsThroughLcm)
{
  for (int i = 0; i <= static_cast<int>(FaultType::ESTOP); ++i)
  {
    FaultCommand c;
    c.fault.type = static_cast<FaultType>(i);
    c.fault.target = "bx0_0";
    c.fault.trigger = FaultTrigger::NEXT_BEHAVIOUR;
    c.fault.behaviour = BehaviourKind::MANIPULATE;
    c.fault.duration = 2.5;
    for (const auto& p : faultParamNames(c.fault.type))
      c.fault.params[p] = 0.25;
    const asm_lcm::fault_command_t m = toLcm(c, 42, 7);
    EXPECT_EQ(m.request_id, 42);
    EXPECT_EQ(m.type, faultTypeName(c.fault.type));
    // encode / decode as on the wire
    std::vector<uint8_t> buf(m.getEncodedSize());
    ASSERT_EQ(m.encode(buf.data(), 0, buf.size()), static_cast<int>(buf.size()));
    asm_lcm::fault_command_t back;
    ASSERT_EQ(back.decode(buf.data(), 0, buf.size()), static_cast<int>(buf.size()));
    FaultCommand d;
    std::string error;
    ASSERT_TRUE(fromLcm(back, d, error)) << error;
    EXPECT_FALSE(d.clear_estop);
    EXPECT_EQ(d.fault.type, c.fault.type);
    EXPECT_EQ(d.fault.target, "bx0_0");
    EXPECT_EQ(d.fault.trigger, FaultTrigger::NEXT_BEHAVIOUR);
    EXPECT_EQ(d.fault.behaviour, BehaviourKind::MANIPULATE);
    EXPECT_EQ(d.fault.duration, 2.5);
    EXPECT_EQ(d.fault.params, c.fault.params);
  }
}

TEST(FaultIo, TriggersAndClearEstop)
{
  FaultCommand c;
  c.fault.type = FaultType::WHEEL_STALL;
  c.fault.trigger = FaultTrigger::AT_STEP;
  c.fault.at_step = 123;
  FaultCommand d;
  std::string error;
  ASSERT_TRUE(fromLcm(toLcm(c, 1), d, error)) << error;
  EXPECT_EQ(d.fault.trigger, FaultTrigger::AT_STEP);
  EXPECT_EQ(d.fault.at_step, 123);
  c.fault.trigger = FaultTrigger::AT_BEHAVIOUR_STEP;
  EXPECT_EQ(toLcm(c, 1).trigger, "AT_BEHAVIOUR_STEP");
  ASSERT_TRUE(fromLcm(toLcm(c, 1), d, error)) << error;
  EXPECT_EQ(d.fault.trigger, FaultTrigger::AT_BEHAVIOUR_STEP);
  EXPECT_EQ(d.fault.at_step, 123);
  c.fault.at_step = 0;
  EXPECT_FALSE(fromLcm(toLcm(c, 1), d, error));
  EXPECT_NE(error.find("behaviour_step: must be >= 1"), std::string::npos) << error;
  c.fault.at_step = 123;
  c.fault.trigger = FaultTrigger::AFTER_TIME;
  c.fault.after = 4.5;
  ASSERT_TRUE(fromLcm(toLcm(c, 1), d, error)) << error;
  EXPECT_EQ(d.fault.trigger, FaultTrigger::AFTER_TIME);
  EXPECT_EQ(d.fault.after, 4.5);
  c.clear_estop = true;
  const auto m = toLcm(c, 2);
  EXPECT_EQ(m.type, CLEAR_ESTOP);
  ASSERT_TRUE(fromLcm(m, d, error));
  EXPECT_TRUE(d.clear_estop);
}

TEST(FaultIo, MalformedMessagesNameTheField)
{
  asm_lcm::fault_command_t m = toLcm(FaultCommand(), 1);
  FaultCommand d;
  std::string error;
  m.type = "FIRE";
  EXPECT_FALSE(fromLcm(m, d, error));
  EXPECT_NE(error.find("type"), std::string::npos) << error;
  m.type = "ESTOP";
  m.trigger = "SOMETIME";
  EXPECT_FALSE(fromLcm(m, d, error));
  EXPECT_NE(error.find("trigger"), std::string::npos) << error;
  m.trigger = "NEXT_BEHAVIOUR";
  m.behaviour = "dance";
  EXPECT_FALSE(fromLcm(m, d, error));
  EXPECT_NE(error.find("behaviour"), std::string::npos) << error;
  m.trigger = "NOW";
  m.param_names = {"distance"};
  m.param_values = {1.0};
  m.num_params = 1;
  EXPECT_FALSE(fromLcm(m, d, error));  // ESTOP takes no parameters
  EXPECT_NE(error.find("params.distance"), std::string::npos) << error;
  m.type = "TRANSIENT_OBSTACLE";
  EXPECT_TRUE(fromLcm(m, d, error)) << error;
  m.duration = -1;
  EXPECT_FALSE(fromLcm(m, d, error));
  EXPECT_NE(error.find("duration"), std::string::npos) << error;
}

TEST(FaultIo, TargetCheckedAgainstTheGoal)
{
  const auto goal =
      asm_planner::parseGoalFile(std::string(ASM_PLANNER_SCENARIOS) + "/single_square.yaml");
  ASSERT_TRUE(goal.outcome.ok());
  const asm_planner::AssemblyModel model(goal.goal);
  Fault f;
  f.type = FaultType::GRASP_FAILURE;
  f.target = "bx0_0";
  EXPECT_EQ(checkFault(f, &model), "");
  f.target = "nope";
  EXPECT_NE(checkFault(f, &model).find("target: no component 'nope'"), std::string::npos);
}

TEST(FaultSchedule, ExampleFileParses)
{
  std::vector<FaultCommand> c;
  std::string error;
  ASSERT_TRUE(parseFaultScheduleFile(SCHEDULE, c, error)) << error;
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c[0].fault.type, FaultType::TRANSIENT_OBSTACLE);
  EXPECT_EQ(c[0].fault.trigger, FaultTrigger::NEXT_BEHAVIOUR);
  EXPECT_EQ(c[0].fault.behaviour, BehaviourKind::GOTO);
  EXPECT_EQ(c[0].fault.duration, 4.0);
  EXPECT_EQ(c[0].fault.params.at("distance"), 1.0);
  EXPECT_EQ(c[1].fault.target, "bx0_0");
  EXPECT_EQ(c[2].fault.trigger, FaultTrigger::AT_STEP);
  EXPECT_EQ(c[2].fault.at_step, 2000);
  EXPECT_EQ(c[4].fault.trigger, FaultTrigger::AFTER_TIME);
  EXPECT_EQ(c[4].fault.after, 300.0);
  EXPECT_TRUE(c[5].clear_estop);
  EXPECT_EQ(c[5].delay, 2.0);
}

TEST(FaultSchedule, BadFieldsAreNamed)
{
  EXPECT_NE(scheduleError("faults: [{type: FIRE}]").find("s.yaml: faults[0].type: unknown"),
            std::string::npos);
  EXPECT_NE(scheduleError("faults: [{target: a}]").find("faults[0].type: missing"),
            std::string::npos);
  EXPECT_NE(scheduleError("faults: [{type: ESTOP}, {type: ESTOP, step: 0}]")
                .find("faults[1].step: must be an integer >= 1"),
            std::string::npos);
  EXPECT_NE(scheduleError("faults: [{type: ESTOP, step: 3, next: goto}]").find("at most one"),
            std::string::npos);
  EXPECT_NE(scheduleError("faults: [{type: ESTOP, behaviour_step: 2.5}]")
                .find("faults[0].behaviour_step: must be an integer >= 1"),
            std::string::npos);
  EXPECT_NE(
      scheduleError("faults: [{type: ESTOP, step: 3, behaviour_step: 3}]").find("at most one"),
      std::string::npos);
  EXPECT_NE(scheduleError("faults: [{type: ESTOP, next: fly}]").find("faults[0].next: unknown"),
            std::string::npos);
  EXPECT_NE(scheduleError("faults: [{type: ESTOP, colour: red}]").find("faults[0].colour"),
            std::string::npos);
  EXPECT_NE(scheduleError("faults: [{type: WHEEL_STALL, params: {dx: 1}}]")
                .find("faults[0].params.dx: not a parameter of WHEEL_STALL"),
            std::string::npos);
  EXPECT_NE(scheduleError("faults: [{type: ESTOP, duration: soon}]")
                .find("faults[0].duration: expected a number"),
            std::string::npos);
  EXPECT_NE(scheduleError("fault: []").find("fault: unknown key"), std::string::npos);
  EXPECT_NE(scheduleError("faults: {a: 1}").find("faults: missing or not a list"),
            std::string::npos);
  EXPECT_NE(scheduleError("faults: [").find("YAML syntax error"), std::string::npos);
  std::vector<FaultCommand> c;
  std::string error;
  EXPECT_FALSE(parseFaultScheduleFile("/nonexistent/f.yaml", c, error));
  EXPECT_NE(error.find("/nonexistent/f.yaml"), std::string::npos);
}

TEST(InjectArgs, OptionsBuildTheCommand)
{
  InjectOptions o;
  std::string error;
  ASSERT_TRUE(parseInjectArgs({"TRANSIENT_OBSTACLE", "--next", "goto", "--duration", "2", "--param",
                               "distance=1.5", "size=0.3", "--url", "memq://", "--wait-status"},
                              o, error))
      << error;
  ASSERT_EQ(o.commands.size(), 1u);
  const Fault& f = o.commands[0].fault;
  EXPECT_EQ(f.type, FaultType::TRANSIENT_OBSTACLE);
  EXPECT_EQ(f.trigger, FaultTrigger::NEXT_BEHAVIOUR);
  EXPECT_EQ(f.duration, 2.0);
  EXPECT_EQ(f.params.at("distance"), 1.5);
  EXPECT_EQ(f.params.at("size"), 0.3);
  EXPECT_EQ(o.url, "memq://");
  EXPECT_TRUE(o.wait_status);
  ASSERT_TRUE(parseInjectArgs({"ESTOP", "--step", "10", "--schedule", SCHEDULE}, o, error));
  EXPECT_EQ(o.commands.size(), 7u);
  EXPECT_EQ(o.commands[0].fault.at_step, 10);
  ASSERT_TRUE(parseInjectArgs({"ESTOP", "--behaviour-step", "40"}, o, error)) << error;
  EXPECT_EQ(o.commands[0].fault.trigger, FaultTrigger::AT_BEHAVIOUR_STEP);
  EXPECT_EQ(o.commands[0].fault.at_step, 40);
  EXPECT_FALSE(parseInjectArgs({"ESTOP", "--behaviour-step", "0"}, o, error));
  EXPECT_NE(error.find("--behaviour-step: must be an integer >= 1"), std::string::npos) << error;
  EXPECT_FALSE(parseInjectArgs({"ESTOP", "--behaviour-step", "4", "--step", "4"}, o, error));
  EXPECT_NE(error.find("at most one"), std::string::npos) << error;
  ASSERT_TRUE(parseInjectArgs({"CLEAR_ESTOP"}, o, error));
  EXPECT_TRUE(o.commands[0].clear_estop);
}

TEST(InjectArgs, BadArgumentsAreNamed)
{
  EXPECT_NE(argsError({}).find("nothing to send"), std::string::npos);
  EXPECT_NE(argsError({"FIRE"}).find("TYPE: unknown fault type 'FIRE'"), std::string::npos);
  EXPECT_NE(argsError({"ESTOP", "--step"}).find("--step: needs a value"), std::string::npos);
  EXPECT_NE(argsError({"ESTOP", "--step", "x"}).find("--step: 'x' is not a number"),
            std::string::npos);
  EXPECT_NE(argsError({"ESTOP", "--after", "1", "--step", "2"}).find("at most one"),
            std::string::npos);
  EXPECT_NE(argsError({"ESTOP", "--next", "fly"}).find("--next: unknown behaviour"),
            std::string::npos);
  EXPECT_NE(argsError({"ESTOP", "--param"}).find("--param: needs name=number"), std::string::npos);
  EXPECT_NE(argsError({"ESTOP", "--param", "a=b"}).find("--param: 'a=b'"), std::string::npos);
  EXPECT_NE(argsError({"ESTOP", "--param", "distance=1"}).find("params.distance"),
            std::string::npos);
  EXPECT_NE(argsError({"ESTOP", "--frobnicate"}).find("--frobnicate: unknown option"),
            std::string::npos);
  EXPECT_NE(argsError({"--target", "a"}).find("without a fault type"), std::string::npos);
  EXPECT_NE(argsError({"ESTOP", "--schedule", "/nonexistent.yaml"}).find("/nonexistent.yaml"),
            std::string::npos);
}

TEST(SimReport, OutcomeCodes)
{
  EXPECT_EQ(outcomeCode(ResultCode::SUCCESS, BehaviourKind::GOTO), 0);
  EXPECT_EQ(outcomeCode(ResultCode::BLOCKED, BehaviourKind::GOTO), 1);
  EXPECT_EQ(outcomeCode(ResultCode::BRACE_FAILED, BehaviourKind::BRACE), 6);
  EXPECT_EQ(outcomeCode(ResultCode::BRACE_FAILED, BehaviourKind::REPOSITION), 7);
  EXPECT_EQ(outcomeCode(ResultCode::COLLISION_STOP, BehaviourKind::GOTO), 9);
  EXPECT_EQ(outcomeCode(ResultCode::ESTOP, BehaviourKind::ALIGN), 13);
  for (int c = 0; c <= static_cast<int>(ResultCode::ESTOP); ++c)
  {
    const auto code = static_cast<ResultCode>(c);
    if (code != ResultCode::BRACE_FAILED)
    {
      EXPECT_STREQ(outcomeName(outcomeCode(code, BehaviourKind::GOTO)), resultName(code));
    }
  }
}

TEST(SimReport, OdomFramesKeepOdometryContinuous)
{
  OdomFrames f;
  const Pose2D belief{1.0, 2.0, 0.3};
  Pose2D ob = f.odomToBase(belief);
  EXPECT_NEAR(ob.x, 1.0, 1e-12);
  const Pose2D after{1.05, 1.98, 0.32};  // Align corrected the belief
  f.jump(belief, after);
  const Pose2D ob2 = f.odomToBase(after);
  EXPECT_NEAR(ob2.x, ob.x, 1e-9);
  EXPECT_NEAR(ob2.y, ob.y, 1e-9);
  EXPECT_NEAR(ob2.yaw, ob.yaw, 1e-9);
  const Pose2D chain = compose(f.worldToOdom(), ob2);
  EXPECT_NEAR(chain.x, after.x, 1e-9);
  EXPECT_NEAR(chain.y, after.y, 1e-9);
  EXPECT_NEAR(chain.yaw, after.yaw, 1e-9);
}

TEST(SimReport, PacerAndApproaches)
{
  StepPacer p;
  EXPECT_EQ(p.next(10.0, 0.02, 0.0), 10.0);
  EXPECT_NEAR(p.next(10.0, 0.02, 1.0), 10.02, 1e-12);
  EXPECT_NEAR(p.next(10.0, 0.02, 1.0), 10.04, 1e-12);
  EXPECT_NEAR(p.next(20.0, 0.02, 2.0), 20.01, 1e-12);  // fell behind: starts afresh
  const auto goal =
      asm_planner::parseGoalFile(std::string(ASM_PLANNER_SCENARIOS) + "/single_square.yaml");
  const asm_planner::AssemblyModel model(goal.goal);
  const Pose2D a1 = model.component(4).approaches[1];
  EXPECT_EQ(matchingApproach(model, 4, a1), 1);
  EXPECT_EQ(matchingApproach(model, 4, Pose2D{a1.x + 1, a1.y, a1.yaw}), -1);
  std::string error;
  EXPECT_EQ(resolveComponent(model, 4, model.component(4).id, error), 4);
  EXPECT_EQ(resolveComponent(model, -1, model.component(4).id, error), 4);
  EXPECT_EQ(resolveComponent(model, 99, "", error), -1);
  EXPECT_NE(error.find("index 99"), std::string::npos);
}
