#include "riskplan/core/check.h"

#include <cstdio>
#include <cstdlib>

namespace riskplan::internal {

void CheckFailed(const char* condition, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "%s:%d: check failed: %s: %s\n", file, line, condition, message.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace riskplan::internal
