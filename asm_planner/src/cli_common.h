/// @file cli_common.h
/// Small helpers shared by the command-line tools (not part of the core library's API).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "asm_planner/assembly_model.h"
#include "asm_planner/goal.h"

namespace asm_planner
{
namespace cli
{
/// Exit codes shared by every CLI.
constexpr int EXIT_OK = 0;
constexpr int EXIT_NO_PLAN = 1;
constexpr int EXIT_INVALID = 2;

/// A one-line JSON object built key by key, in insertion order.
class JsonLine
{
 public:
  JsonLine& add(const std::string& key, const std::string& value);
  JsonLine& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  JsonLine& add(const std::string& key, double value);
  JsonLine& add(const std::string& key, int64_t value);
  JsonLine& add(const std::string& key, int value) { return add(key, static_cast<int64_t>(value)); }
  JsonLine& add(const std::string& key, std::size_t value)
  {
    return add(key, static_cast<int64_t>(value));
  }
  JsonLine& add(const std::string& key, bool value);
  /// Adds a value that is already JSON text (a number too large for int64, an array...).
  JsonLine& addRaw(const std::string& key, const std::string& json);
  std::string str() const;

 private:
  std::vector<std::pair<std::string, std::string>> fields_;
};

/// JSON string literal of `s` (quotes included).
std::string jsonQuote(const std::string& s);

/// Prints `message` to stderr (and a JSON line with status INVALID_REQUEST when `json`);
/// returns EXIT_INVALID.
int invalidRequest(bool json, const std::string& message);

/// Strict number parsing for flags: false when `text` is not entirely a number.
bool parseInt(const std::string& text, long& value);
bool parseDouble(const std::string& text, double& value);
/// A number of lattice states, 0 .. MAX_LATTICE_STATES (DriveOptions::lattice_states).
bool parseLatticeStates(const std::string& text, uint64_t& value);
/// The whitespace-separated numbers of `text` ("x y sx sy"); false when one is not a number.
bool parseNumbers(const std::string& text, std::vector<double>& values);
/// Help text and error message of the CLIs' --obstacle flag.
constexpr const char* OBSTACLE_FLAG_ERROR =
    "--obstacle takes \"x y sx sy [yaw]\" with positive sizes";
/// An observed obstacle from `text` ("x y sx sy [yaw]", sizes positive), named observed_`index`;
/// false when `text` is not that.
bool parseObstacle(const std::string& text, std::size_t index, ObstacleSpec& obstacle);
/// Component indices of the comma-separated ids `list` (flag `flag`); false, with `error`
/// naming the flag and the id, on an id the goal does not have.
bool parseComponentIds(const AssemblyModel& model, const std::string& flag, const std::string& list,
                       std::vector<int>& out, std::string& error);
/// The value after flag argv[i] into `value` (i moves on to it); false when there is none.
bool takeValue(int argc, char** argv, int& i, std::string& value);

}  // namespace cli
}  // namespace asm_planner
