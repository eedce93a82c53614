// The memory budget: the most memory one input-sized allocation may take. Every size that comes
// from a file or a flag (map and voxel dimensions, world extents, robot radius, flights, runs) is
// checked against it before the memory is allocated, so a tiny file that declares a huge map is
// refused with a message instead of ending in std::bad_alloc or the out-of-memory killer.
//
// Default kDefaultMemoryBudgetInBytes (4 GiB); `riskplan --memory-budget GIB` sets it for the
// process. Not thread-safe to change while loaders run: set it once at start-up.
#pragma once

#include <cstdint>
#include <string>

namespace riskplan {

inline constexpr double kDefaultMemoryBudgetInBytes = 4.0 * 1024 * 1024 * 1024;
// What loading a map and searching it takes per cell, as the loaders count it: the grid (1 byte),
// the dense risk map (4 bytes) and a search's per-vertex state (about 16 bytes: cost, parent,
// generation, heap index), rounded up.
inline constexpr double kBytesPerMapCell = 24.0;

double MemoryBudgetInBytes();
void SetMemoryBudgetInBytes(double bytes);

// Empty when `bytes` fits the budget; otherwise "<what> needs 9.8 GiB, more than the memory
// budget of 4 GiB (riskplan --memory-budget GIB)". `what` names the file and field or the flag.
std::string CheckMemoryBudget(double bytes, const std::string& what);

// "9.8 GiB", "512 MiB", "12 KiB".
std::string FormatBytes(double bytes);

}  // namespace riskplan
