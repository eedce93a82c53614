// A limit on repeated library messages. OctoMap reports every out-of-bounds key or ray on
// std::cerr ("WARNING: ..." / "ERROR: ...", octomap_types.h OCTOMAP_WARNING_STR), once per call:
// a flight or a map conversion that hits its bounds in a loop would write megabytes of the same
// line. RepeatedMessageLimit filters a stream's lines that start with such a library prefix: each
// kind of message (its text with the digits left out) is shown `shown_per_kind` times, then
// counted; the count is reported when the limit ends. Every other line passes through unchanged
// and at once (progress lines ending in '\r' included).
#pragma once

#include <cstddef>
#include <map>
#include <ostream>
#include <streambuf>
#include <string>

namespace riskplan::experiments {

struct RepeatedMessageLimitOptions {
  // Times each kind of library message is shown before it is only counted (>= 1).
  int shown_per_kind = 3;
  // Kinds tracked separately; further kinds share one count (>= 1).
  int max_kinds = 64;
  bool IsValid(std::string* error) const;
};

// While it lives, the lines written to `stream` go through the filter; the destructor prints
// "riskplan: N repeated library messages were not shown" when any were held back, and gives the
// stream its own buffer back. Not thread-safe (neither is interleaved writing to std::cerr).
class RepeatedMessageLimit : private std::streambuf {
 public:
  explicit RepeatedMessageLimit(std::ostream& stream, RepeatedMessageLimitOptions options = {});
  ~RepeatedMessageLimit() override;
  RepeatedMessageLimit(const RepeatedMessageLimit&) = delete;
  RepeatedMessageLimit& operator=(const RepeatedMessageLimit&) = delete;

  // Library messages held back so far.
  std::size_t suppressed() const { return suppressed_; }

 private:
  enum class Line { kUndecided, kPassThrough, kLibrary };
  int_type overflow(int_type c) override;
  int sync() override;
  void Decide();
  void EndLibraryLine();

  std::ostream& stream_;
  std::streambuf* target_;
  RepeatedMessageLimitOptions options_;
  Line line_kind_ = Line::kUndecided;
  std::string line_;
  std::map<std::string, int> seen_;  // kind -> times written
  std::size_t suppressed_ = 0;
};

}  // namespace riskplan::experiments
