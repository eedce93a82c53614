// Quoting for command lines that riskplan prints or hands to /bin/sh (plot scripts, the
// "Reproduce:" line of a summary).
#pragma once

#include <string>
#include <vector>

namespace riskplan::experiments {

// `text` as one shell word: unchanged when it is plain (letters, digits, ._,/:=+-), else
// single-quoted with each ' written as '\''.
std::string ShellWord(const std::string& text);

// The words joined by spaces, each passed through ShellWord.
std::string ShellCommand(const std::vector<std::string>& words);

}  // namespace riskplan::experiments
