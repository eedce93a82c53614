// The field checks that Options::IsValid functions share: the first failing check writes
// "name = value must be ..." to the message, later checks leave it alone, and FinishOptionChecks
// turns an empty message into success.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace riskplan {

// Appends "name = value must be finite and > 0" when !(v > 0) or v is not finite.
inline void RequirePositive(std::ostringstream& msg, const char* name, double v) {
  if (msg.str().empty() && !(v > 0.0 && std::isfinite(v))) {
    msg << name << " = " << v << " must be finite and > 0";
  }
}

// Appends "name = value must be finite and >= 0" when !(v >= 0) or v is not finite.
inline void RequireNonNegative(std::ostringstream& msg, const char* name, double v) {
  if (msg.str().empty() && !(v >= 0.0 && std::isfinite(v))) {
    msg << name << " = " << v << " must be finite and >= 0";
  }
}

// True when no check failed (the message is empty); otherwise the message goes to *error (if
// given).
inline bool FinishOptionChecks(const std::ostringstream& msg, std::string* error) {
  if (msg.str().empty()) return true;
  if (error) *error = msg.str();
  return false;
}

}  // namespace riskplan
