#include "riskplan/framework/shell_word.h"

namespace riskplan::experiments {

std::string ShellWord(const std::string& text) {
  if (!text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789._,/:=+-") == std::string::npos) {
    return text;
  }
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string ShellCommand(const std::vector<std::string>& words) {
  std::string command;
  for (const std::string& w : words) {
    if (!command.empty()) command += ' ';
    command += ShellWord(w);
  }
  return command;
}

}  // namespace riskplan::experiments
