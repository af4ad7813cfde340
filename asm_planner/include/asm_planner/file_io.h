/// @file file_io.h
/// Writing files whole or not at all (plans, pictures, evaluations).
#pragma once

#include <string>

namespace asm_planner
{
/// Writes `text` to `path` through a temporary file (`path`.tmp) and a rename: a reader sees
/// the old file or the new one, never a part. False, with `error` naming the file and the
/// system's reason, when it cannot (the temporary file is removed, the target untouched).
bool writeFileWhole(const std::string& path, const std::string& text, std::string& error);
}  // namespace asm_planner
