/// @file lattice_main.cpp
/// `rosrun asm_planner lattice W H [options]`: prints a W x H lattice goal file on stdout.

#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "asm_planner/goal_parser.h"
#include "asm_planner/lattice.h"
#include "cli_common.h"

namespace
{
using asm_planner::LatticeOptions;
namespace cli = asm_planner::cli;

const char* const USAGE =
    "usage: lattice W H [--spacing M] [--margin M] [--storage-depth M] [--node-height M]\n"
    "               [--carry-height M] [--obstacles N] [--seed S] [--name NAME] [--help]\n"
    "Prints a goal file (YAML) for a W x H square lattice on stdout.\n"
    "  W, H               cells along x and y (1..64)\n"
    "  --spacing M        node centre to node centre, metres (default 2)\n"
    "  --margin M         free floor around the structure, metres (default 3)\n"
    "  --storage-depth M  depth of the storage strip along the south wall (default 2; grows\n"
    "                     when the slots need more)\n"
    "  --node-height M    height of the node centres (default 0.5)\n"
    "  --carry-height M   the robot carries components with their underside this high\n"
    "                     (robots.manipulator.carry_height; default 0: carried low)\n"
    "  --obstacles N      random box obstacles in the free floor (default 0)\n"
    "  --seed S           seed of the obstacle placement (default 0)\n"
    "  --name NAME        goal name (default lattice_WxH)\n"
    "Exit status: 0 goal printed, 2 bad arguments.\n";

int usageError(const std::string& msg)
{
  std::cerr << "lattice: " << msg << "\n" << USAGE;
  return cli::EXIT_INVALID;
}

/// Text safe inside a YAML comment line.
std::string commentSafe(const std::string& s)
{
  std::string out;
  for (char c : s)
    out += (static_cast<unsigned char>(c) < 0x20) ? '?' : c;
  return out;
}

}  // namespace

int main(int argc, char** argv)
{
  LatticeOptions options;
  std::vector<std::string> positional;
  std::string command = "lattice";
  for (int i = 1; i < argc; ++i)
    command += std::string(" ") + argv[i];

  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      std::cout << USAGE;
      return cli::EXIT_OK;
    }
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0)
    {
      positional.push_back(arg);
      continue;
    }
    std::string value;
    const std::size_t eq = arg.find('=');
    if (eq != std::string::npos)
    {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    }
    else if (arg == "--spacing" || arg == "--margin" || arg == "--storage-depth" ||
             arg == "--node-height" || arg == "--carry-height" || arg == "--obstacles" ||
             arg == "--seed" || arg == "--name")
    {
      if (i + 1 >= argc)
        return usageError("option " + arg + " needs a value");
      value = argv[++i];
    }
    else
    {
      return usageError("unknown option '" + arg + "'");
    }
    double d = 0.0;
    long n = 0;
    if (arg == "--spacing" || arg == "--margin" || arg == "--storage-depth" ||
        arg == "--node-height" || arg == "--carry-height")
    {
      if (!cli::parseDouble(value, d))
        return usageError("option " + arg + " needs a number, found '" + value + "'");
      (arg == "--spacing"         ? options.spacing
       : arg == "--margin"        ? options.margin
       : arg == "--storage-depth" ? options.storage_depth
       : arg == "--node-height"   ? options.node_height
                                  : options.carry_height) = d;
    }
    else if (arg == "--obstacles")
    {
      if (!cli::parseInt(value, n) || n < 0 || n > std::numeric_limits<int>::max())
        return usageError("option --obstacles needs a non-negative integer, found '" + value + "'");
      options.obstacles = static_cast<int>(n);
    }
    else if (arg == "--seed")
    {
      if (!cli::parseInt(value, n) || n < 0 ||
          n > static_cast<long>(std::numeric_limits<unsigned>::max()))
        return usageError("option --seed needs an integer between 0 and " +
                          std::to_string(std::numeric_limits<unsigned>::max()) + ", found '" +
                          value + "'");
      options.seed = static_cast<unsigned>(n);
    }
    else if (arg == "--name")
    {
      if (value.empty())
        return usageError("option --name needs a non-empty value");
      options.name = value;
    }
    else
    {
      return usageError("unknown option '" + arg + "'");
    }
  }
  if (positional.size() != 2)
    return usageError("expected the two arguments W and H, found " +
                      std::to_string(positional.size()));
  long w = 0;
  long h = 0;
  // The ranges are checked by makeLatticeGoal; here only the syntax.
  if (!cli::parseInt(positional[0], w) || w < 0 || w > 1000)
    return usageError("W must be an integer between 1 and 64, found '" + positional[0] + "'");
  if (!cli::parseInt(positional[1], h) || h < 0 || h > 1000)
    return usageError("H must be an integer between 1 and 64, found '" + positional[1] + "'");
  options.width = static_cast<int>(w);
  options.height = static_cast<int>(h);

  asm_planner::GoalSpec goal;
  const asm_planner::Outcome made = asm_planner::makeLatticeGoal(options, goal);
  if (!made.ok())
  {
    std::cerr << "lattice: " << made.message << "\n";
    return cli::EXIT_INVALID;
  }
  const std::string text = "# Generated by: " + commentSafe(command) +
                           "\n# Goal file schema: asm_planner/README.md\n" +
                           asm_planner::goalToYaml(goal);
  // Defensive: never print a goal the parser would refuse.
  const asm_planner::GoalParseResult check = asm_planner::parseGoalString(text, "<lattice output>");
  if (!check.outcome.ok())
  {
    std::cerr << "lattice: internal error: the generated goal does not validate:\n";
    for (const asm_planner::GoalError& e : check.errors)
      std::cerr << "  " << e.str() << "\n";
    return cli::EXIT_INVALID;
  }
  std::cout << text;
  return cli::EXIT_OK;
}
