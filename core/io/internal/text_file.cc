#include "riskplan/core/io/internal/text_file.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "riskplan/core/io/input_file.h"

namespace riskplan::internal {

bool TextFile::Open(const std::string& path, std::string* error) {
  path_ = path;
  text_.clear();
  pos_ = 0;
  line_number_ = 0;
  num_lines_ = 0;
  if (!ReadInputFile(path, &text_, error)) return false;
  for (char c : text_) num_lines_ += c == '\n';
  if (!text_.empty() && text_.back() != '\n') ++num_lines_;
  return true;
}

bool TextFile::NextLine(std::string_view* line) {
  if (pos_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', pos_);
  if (end == std::string::npos) end = text_.size();
  std::string_view l(text_.data() + pos_, end - pos_);
  if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
  pos_ = end + 1;
  ++line_number_;
  *line = l;
  return true;
}

bool TextFile::NextNonBlankLine(std::string_view* line) {
  while (NextLine(line)) {
    if (!IsBlank(*line)) return true;
  }
  return false;
}

bool TextFile::FailAt(std::string* error, int line, const std::string& what) const {
  if (error) *error = path_ + ":" + std::to_string(line) + ": " + what;
  return false;
}

bool TextFile::FailAtEnd(std::string* error, const std::string& what) const {
  return FailAt(error, num_lines_ + 1, what);
}

bool IsBlank(std::string_view line) {
  for (char c : line) {
    if (c != ' ' && c != '\t') return false;
  }
  return true;
}

std::vector<std::string_view> SplitBlanks(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::vector<std::string_view> SplitTabs(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', start);
    if (tab == std::string_view::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, tab - start));
    start = tab + 1;
  }
}

bool ParseInt(std::string_view token, int* value) {
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, *value);
  return r.ec == std::errc() && r.ptr == end;
}

bool ParseDouble(std::string_view token, double* value) {
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, *value, std::chars_format::general);
  return r.ec == std::errc() && r.ptr == end;
}

std::string Quote(std::string_view token) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (token.size() > kMax) out += "...";
  out += "'";
  return out;
}

}  // namespace riskplan::internal
