#include "riskplan/core/memory_budget.h"

#include <cmath>
#include <cstdio>

namespace riskplan {
namespace {
double g_budget = kDefaultMemoryBudgetInBytes;
}  // namespace

double MemoryBudgetInBytes() { return g_budget; }
void SetMemoryBudgetInBytes(double bytes) { g_budget = bytes; }

std::string FormatBytes(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 6) {
    bytes /= 1024.0;
    ++u;
  }
  char buf[64];
  if (!std::isfinite(bytes)) return "more than 1024 EiB";
  std::snprintf(buf, sizeof buf, bytes < 10 && u > 0 ? "%.1f %s" : "%.0f %s", bytes, units[u]);
  return buf;
}

std::string CheckMemoryBudget(double bytes, const std::string& what) {
  if (!(bytes > g_budget)) return "";
  return what + " needs " + FormatBytes(bytes) + ", more than the memory budget of " +
         FormatBytes(g_budget) + " (riskplan --memory-budget GIB)";
}

}  // namespace riskplan
