// Line-oriented reading of small text files for the loaders of core/io/ (planners-internal).
// The whole file is read at once (the largest shipped file is under 2 MB); lines are numbered
// from 1 and every error is formatted "path:line: what is wrong", the form editors and CI logs
// turn into links.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace riskplan::internal {

class TextFile {
 public:
  // Reads `path`; on failure writes "path: cannot open: <reason>" into *error.
  bool Open(const std::string& path, std::string* error);

  // The next line without its terminator ("\n" or "\r\n"); false at the end of the file.
  bool NextLine(std::string_view* line);
  // Like NextLine, but skips lines that are empty or hold only blanks.
  bool NextNonBlankLine(std::string_view* line);
  // Number of the line NextLine returned last (0 before the first).
  int line_number() const { return line_number_; }
  const std::string& path() const { return path_; }

  // "path:line: what" for the current line; always returns false, so a loader can
  // `return file.Fail(error, "...")`.
  bool Fail(std::string* error, const std::string& what) const {
    return FailAt(error, line_number_, what);
  }
  bool FailAt(std::string* error, int line, const std::string& what) const;
  // "path:N: file ends ..." where N is one past the last line.
  bool FailAtEnd(std::string* error, const std::string& what) const;

 private:
  std::string path_;
  std::string text_;
  std::size_t pos_ = 0;
  int line_number_ = 0;
  int num_lines_ = 0;
};

// Splits on blanks (spaces, tabs); empty fields are dropped.
std::vector<std::string_view> SplitBlanks(std::string_view line);
// Splits on tabs only, keeping empty fields.
std::vector<std::string_view> SplitTabs(std::string_view line);
bool IsBlank(std::string_view line);

// Strict number parsing: the whole token must be the number (no trailing characters, no
// leading '+'). ParseDouble accepts "nan" / "inf" so callers can name them in their error.
bool ParseInt(std::string_view token, int* value);
bool ParseDouble(std::string_view token, double* value);

// `token` quoted for an error message: shortened if long, bytes outside printable ASCII as \xNN.
std::string Quote(std::string_view token);

}  // namespace riskplan::internal
