// Reading a whole input file with bounds: a regular file must fit the memory budget
// (core/memory_budget.h); a FIFO or pipe (`--map <(...)`) is read up to kMaxPipeInputBytes;
// a device, socket or folder is refused (`--map /dev/zero` would otherwise read until memory runs
// out). Messages start with the path: "x.map: is a character device, not a file to read".
#pragma once

#include <string>

namespace riskplan {

inline constexpr double kMaxPipeInputBytes = 1024.0 * 1024 * 1024;  // 1 GiB

bool ReadInputFile(const std::string& path, std::string* text, std::string* error);

}  // namespace riskplan
