// Writes a whole file atomically: the text goes to "<path>.tmp.<pid>" in the same directory, is
// flushed and renamed over `path` (atomic within one file system). On failure the temporary is
// removed and an existing `path` is untouched.
#pragma once

#include <string>

namespace riskplan::calibration::internal {

bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error);

}  // namespace riskplan::calibration::internal
