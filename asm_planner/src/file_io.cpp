/// @file file_io.cpp
/// writeFileWhole() (file_io.h).

#include "asm_planner/file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace asm_planner
{
bool writeFileWhole(const std::string& path, const std::string& text, std::string& error)
{
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f || !(f << text) || !f.flush())
    {
      error = "cannot write " + path + ": " + std::strerror(errno);
      std::remove(tmp.c_str());
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    error = "cannot write " + path + ": " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}
}  // namespace asm_planner
