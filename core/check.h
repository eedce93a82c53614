// Contract checks that stay on in every build type (unlike assert, which Release compiles out).
// A failed check is a programming error: it prints the condition, where it failed and a message
// naming the values, then aborts. Bad input is never checked this way: it is reported through
// IsValid or a status (style: three error channels).
#pragma once

#include <string>

namespace riskplan::internal {
[[noreturn]] void CheckFailed(const char* condition, const char* file, int line,
                              const std::string& message);
}  // namespace riskplan::internal

// RISKPLAN_CHECK(condition, message): `message` (anything convertible to std::string) is built
// only when the check fails.
#define RISKPLAN_CHECK(condition, message)                                          \
  do {                                                                              \
    if (!(condition)) [[unlikely]] {                                                \
      ::riskplan::internal::CheckFailed(#condition, __FILE__, __LINE__, (message)); \
    }                                                                               \
  } while (false)
