/// @file reachable_main.cpp
/// `rosrun asm_planner reachable GOAL.yaml [--obstacle "x y sx sy [yaw]"]... [--installed IDS]
/// [--away IDS] [--resolution M] [--yaw-steps N] [--json]`: proves which components not
/// installed can never be installed (reachability.h).

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/goal_parser.h"
#include "asm_planner/reachability.h"
#include "cli_common.h"

namespace
{
using namespace asm_planner;

const char* const USAGE =
    "usage: reachable GOAL.yaml [--obstacle \"x y sx sy [yaw]\"]... [--installed ID,...]\n"
    "                 [--away ID,...] [--margin M] [--resolution M] [--yaw-steps N] [--json]\n"
    "Proves which components not installed can never be installed: the robot carrying one\n"
    "from its pick pose reaches none of its approach poses, in any order of the components\n"
    "that can leave storage (a grid search that over-approximates the free space).\n"
    "  --obstacle \"x y sx sy [yaw]\"  an obstacle observed at (x, y), sx x sy (repeatable)\n"
    "  --installed ID,...  components installed (obstacles; not asked about)\n"
    "  --away ID,...       components out of their slots, not installed (counted installable)\n"
    "  --model holonomic|skid-steer  holonomic (default): any motion over a grid that\n"
    "                      over-approximates the free space, a proof; skid-steer: turns in\n"
    "                      place and straight drives on a 16-heading lattice with the drive\n"
    "                      planner's geometry and margins (exhaustive, not a proof)\n"
    "  --margin M          clearance kept from walls and obstacles (m, default 0; the drive\n"
    "                      planner keeps 0.08 between its docking segments)\n"
    "  --resolution M      grid cell (m, default 0.05)\n"
    "  --yaw-steps N       yaw slices of a turn (default 144)\n"
    "  --json              a JSON line last (status, impossible, states, time_s)\n"
    "Exit status: 0 nothing proved impossible, 1 some component can never be installed\n"
    "(INFEASIBLE), 2 bad arguments or goal file.\n";

}  // namespace

int main(int argc, char** argv)
{
  std::string goal_path, installed_ids, away_ids;
  bool json = false, paths = false;
  ReachabilityOptions options;
  ReachabilityQuery query;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](std::string& v) { return cli::takeValue(argc, argv, i, v); };
    std::string v;
    long steps = 0;
    if (arg == "--help" || arg == "-h")
    {
      std::cout << USAGE;
      return cli::EXIT_OK;
    }
    if (arg == "--json")
      json = true;
    else if (arg == "--paths")
      paths = true;
    else if (arg == "--obstacle")
    {
      ObstacleSpec o;
      if (!value(v) || !cli::parseObstacle(v, query.obstacles.size(), o))
        return cli::invalidRequest(json, cli::OBSTACLE_FLAG_ERROR);
      query.obstacles.push_back(o);
    }
    else if (arg == "--installed")
    {
      if (!value(installed_ids))
        return cli::invalidRequest(json, "--installed takes a comma-separated list of ids");
    }
    else if (arg == "--away")
    {
      if (!value(away_ids))
        return cli::invalidRequest(json, "--away takes a comma-separated list of ids");
    }
    else if (arg == "--resolution")
    {
      if (!value(v) || !cli::parseDouble(v, options.resolution) || options.resolution < 0.01 ||
          options.resolution > 0.5)
        return cli::invalidRequest(json, "--resolution takes metres in [0.01, 0.5]");
    }
    else if (arg == "--model")
    {
      if (!value(v) || (v != "holonomic" && v != "skid-steer"))
        return cli::invalidRequest(json, "--model takes holonomic or skid-steer");
      options.model =
          v == "holonomic" ? ReachabilityModel::HOLONOMIC : ReachabilityModel::SKID_STEER;
    }
    else if (arg == "--margin")
    {
      if (!value(v) || !cli::parseDouble(v, options.fixed_margin) || options.fixed_margin < 0 ||
          options.fixed_margin > 0.5)
        return cli::invalidRequest(json, "--margin takes metres in [0, 0.5]");
    }
    else if (arg == "--yaw-steps")
    {
      if (!value(v) || !cli::parseInt(v, steps) || steps < 8 || steps > 720)
        return cli::invalidRequest(json, "--yaw-steps takes an integer in [8, 720]");
      options.yaw_steps = static_cast<int>(steps);
    }
    else if (!arg.empty() && arg[0] == '-')
      return cli::invalidRequest(json, "unknown option " + arg + "\n" + USAGE);
    else if (goal_path.empty())
      goal_path = arg;
    else
      return cli::invalidRequest(json, "too many arguments\n" + std::string(USAGE));
  }
  if (goal_path.empty())
    return cli::invalidRequest(json, "a goal file is required\n" + std::string(USAGE));

  GoalParseResult parsed = parseGoalFile(goal_path);
  if (!parsed.outcome.ok())
  {
    const std::string first =
        parsed.errors.empty() ? parsed.outcome.message : parsed.errors[0].str();
    for (const GoalError& e : parsed.errors)
      std::cerr << e.str() << "\n";
    if (json)
      std::cout << cli::JsonLine()
                       .add("status", statusName(parsed.outcome.code))
                       .add("message", first)
                       .str()
                << std::endl;
    return cli::EXIT_INVALID;
  }
  const AssemblyModel model(parsed.goal);
  std::string error;
  if (!cli::parseComponentIds(model, "--installed", installed_ids, query.installed, error) ||
      !cli::parseComponentIds(model, "--away", away_ids, query.away, error))
    return cli::invalidRequest(json, error);

  const ReachabilityResult r = checkInstallable(model, query, options);
  if (r.outcome.code == StatusCode::INVALID_REQUEST)
    return cli::invalidRequest(json, r.outcome.message);
  std::string impossible = "[";
  int checked = 0;
  for (const ComponentReachability& c : r.components)
  {
    ++checked;
    if (c.possible && paths)
    {
      std::cout << model.component(c.component).id << ":";
      for (std::size_t k = 0; k < c.path.size(); ++k)
        if (k == 0 || k + 1 == c.path.size() ||
            std::hypot(c.path[k].x - c.path[k - 1].x, c.path[k].y - c.path[k - 1].y) < 1e-9 ||
            std::fabs(std::remainder(c.path[k].yaw - c.path[k + 1].yaw, 2 * M_PI)) > 1e-9)
          std::cout << " (" << c.path[k].x << ", " << c.path[k].y << ", " << c.path[k].yaw << ")";
      std::cout << "\n";
    }
    if (c.possible)
      continue;
    std::cout << c.reason << "\n";
    impossible +=
        (impossible.size() > 1 ? "," : "") + cli::jsonQuote(model.component(c.component).id);
  }
  impossible += "]";
  std::cout << statusName(r.outcome.code) << ": " << r.outcome.message << "\n";
  if (json)
    std::cout << cli::JsonLine()
                     .add("status", statusName(r.outcome.code))
                     .add("message", r.outcome.message)
                     .add("components_checked", checked)
                     .addRaw("impossible", impossible)
                     .add("states", static_cast<int64_t>(r.states))
                     .add("time_s", r.seconds)
                     .str()
              << std::endl;
  return r.outcome.ok() ? cli::EXIT_OK : cli::EXIT_NO_PLAN;
}
