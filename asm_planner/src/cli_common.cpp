#include "cli_common.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "asm_planner/drive_planner.h"

namespace asm_planner
{
namespace cli
{
std::string jsonQuote(const std::string& s)
{
  std::string out = "\"";
  for (char ch : s)
  {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (ch)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20)
        {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        }
        else
        {
          out += ch;
        }
    }
  }
  return out + "\"";
}

JsonLine& JsonLine::add(const std::string& key, const std::string& value)
{
  fields_.emplace_back(key, jsonQuote(value));
  return *this;
}

JsonLine& JsonLine::add(const std::string& key, double value)
{
  if (!std::isfinite(value))
  {
    fields_.emplace_back(key, "null");
    return *this;
  }
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.10g", value);
  fields_.emplace_back(key, buf);
  return *this;
}

JsonLine& JsonLine::add(const std::string& key, int64_t value)
{
  fields_.emplace_back(key, std::to_string(value));
  return *this;
}

JsonLine& JsonLine::add(const std::string& key, bool value)
{
  fields_.emplace_back(key, value ? "true" : "false");
  return *this;
}

JsonLine& JsonLine::addRaw(const std::string& key, const std::string& json)
{
  fields_.emplace_back(key, json);
  return *this;
}

std::string JsonLine::str() const
{
  std::string out = "{";
  for (std::size_t i = 0; i < fields_.size(); ++i)
  {
    if (i)
      out += ", ";
    out += jsonQuote(fields_[i].first) + ": " + fields_[i].second;
  }
  return out + "}";
}

int invalidRequest(bool json, const std::string& message)
{
  std::cerr << message << "\n";
  if (json)
    std::cout << JsonLine().add("status", "INVALID_REQUEST").add("message", message).str()
              << std::endl;
  return EXIT_INVALID;
}

bool parseInt(const std::string& text, long& value)
{
  if (text.empty())
    return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0')
    return false;
  value = v;
  return true;
}

bool parseLatticeStates(const std::string& text, uint64_t& value)
{
  long n = 0;
  if (!parseInt(text, n) || n < 0 || static_cast<uint64_t>(n) > MAX_LATTICE_STATES)
    return false;
  value = static_cast<uint64_t>(n);
  return true;
}

bool parseDouble(const std::string& text, double& value)
{
  if (text.empty())
    return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || *end != '\0' || !std::isfinite(v))
    return false;
  value = v;
  return true;
}

bool parseNumbers(const std::string& text, std::vector<double>& values)
{
  values.clear();
  std::istringstream in(text);
  std::string tok;
  while (in >> tok)
  {
    double v;
    if (!parseDouble(tok, v))
      return false;
    values.push_back(v);
  }
  return true;
}

bool parseObstacle(const std::string& text, std::size_t index, ObstacleSpec& obstacle)
{
  std::vector<double> nums;
  if (!parseNumbers(text, nums) || (nums.size() != 4 && nums.size() != 5) || nums[2] <= 0 ||
      nums[3] <= 0)
    return false;
  obstacle = ObstacleSpec();
  obstacle.id = "observed_" + std::to_string(index);
  obstacle.center = {{nums[0], nums[1]}};
  obstacle.size = {{nums[2], nums[3]}};
  obstacle.yaw = nums.size() == 5 ? nums[4] : 0.0;
  return true;
}

bool parseComponentIds(const AssemblyModel& model, const std::string& flag, const std::string& list,
                       std::vector<int>& out, std::string& error)
{
  std::istringstream in(list);
  std::string id;
  while (std::getline(in, id, ','))
  {
    if (id.empty())
      continue;
    const int c = model.indexOf(id);
    if (c < 0)
    {
      error = flag + ": no component '" + id + "' in the goal";
      return false;
    }
    out.push_back(c);
  }
  return true;
}

bool takeValue(int argc, char** argv, int& i, std::string& value)
{
  if (i + 1 >= argc)
    return false;
  value = argv[++i];
  return true;
}

}  // namespace cli
}  // namespace asm_planner
