#include "riskplan/framework/repeated_messages.h"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace riskplan::experiments {
namespace {

// OctoMap's message prefixes (octomap_types.h).
constexpr std::string_view kPrefixes[] = {"WARNING: ", "ERROR: "};

// The kind of a message: its text without digits, so "key ( 1e+09 0 0 )" and "key ( 2e+09 0 0 )"
// count as one.
std::string KindOf(const std::string& line) {
  std::string kind;
  for (char c : line) {
    if (std::isdigit(static_cast<unsigned char>(c)) == 0) kind += c;
  }
  return kind;
}

}  // namespace

bool RepeatedMessageLimitOptions::IsValid(std::string* error) const {
  if (shown_per_kind < 1) {
    *error = "shown_per_kind = " + std::to_string(shown_per_kind) + " must be >= 1";
    return false;
  }
  if (max_kinds < 1) {
    *error = "max_kinds = " + std::to_string(max_kinds) + " must be >= 1";
    return false;
  }
  return true;
}

RepeatedMessageLimit::RepeatedMessageLimit(std::ostream& stream,
                                           RepeatedMessageLimitOptions options)
    : stream_(stream), target_(stream.rdbuf()), options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) options_ = RepeatedMessageLimitOptions{};
  stream_.rdbuf(this);
}

RepeatedMessageLimit::~RepeatedMessageLimit() {
  if (!line_.empty()) {
    if (line_kind_ == Line::kLibrary) {
      line_ += '\n';
      EndLibraryLine();
    } else {
      target_->sputn(line_.data(), static_cast<std::streamsize>(line_.size()));
    }
  }
  stream_.rdbuf(target_);
  if (suppressed_ > 0) {
    stream_ << "riskplan: " << suppressed_ << " repeated library message"
            << (suppressed_ == 1 ? " was" : "s were") << " not shown" << std::endl;
  }
}

// Decides a line's kind as soon as its first characters tell: a library prefix, or not one.
void RepeatedMessageLimit::Decide() {
  bool could_be_prefix = false;
  for (std::string_view prefix : kPrefixes) {
    const std::size_t n = std::min(prefix.size(), line_.size());
    if (std::string_view(line_).substr(0, n) != prefix.substr(0, n)) continue;
    if (line_.size() >= prefix.size()) {
      line_kind_ = Line::kLibrary;
      return;
    }
    could_be_prefix = true;
  }
  if (could_be_prefix) return;
  line_kind_ = Line::kPassThrough;
  target_->sputn(line_.data(), static_cast<std::streamsize>(line_.size()));
  line_.clear();
}

void RepeatedMessageLimit::EndLibraryLine() {
  std::string kind = KindOf(line_);
  if (seen_.count(kind) == 0 && static_cast<int>(seen_.size()) >= options_.max_kinds) {
    kind = "";  // the shared count of kinds beyond max_kinds
  }
  const int times = ++seen_[kind];
  if (times <= options_.shown_per_kind) {
    target_->sputn(line_.data(), static_cast<std::streamsize>(line_.size()));
    if (times == options_.shown_per_kind) {
      static constexpr std::string_view kNote =
          "riskplan: further messages like the one above are counted, not shown\n";
      target_->sputn(kNote.data(), static_cast<std::streamsize>(kNote.size()));
    }
  } else {
    ++suppressed_;
  }
  line_.clear();
}

RepeatedMessageLimit::int_type RepeatedMessageLimit::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const char ch = traits_type::to_char_type(c);
  if (line_kind_ == Line::kPassThrough) {
    if (traits_type::eq_int_type(target_->sputc(ch), traits_type::eof())) return traits_type::eof();
  } else {
    line_ += ch;
    if (line_kind_ == Line::kUndecided) Decide();
    if (line_kind_ == Line::kLibrary && ch == '\n') EndLibraryLine();
  }
  if (ch == '\n' || ch == '\r') line_kind_ = Line::kUndecided;
  return c;
}

// A flush forwards what is decided; a library line is held until its end.
int RepeatedMessageLimit::sync() {
  if (line_kind_ == Line::kUndecided && !line_.empty()) {
    line_kind_ = Line::kPassThrough;
    target_->sputn(line_.data(), static_cast<std::streamsize>(line_.size()));
    line_.clear();
  }
  return target_->pubsync();
}

}  // namespace riskplan::experiments
