#include "riskplan/cli/cli_support.h"

#include <charconv>
#include <iostream>
#include <vector>

namespace riskplan::cli {

void Fail(const std::string& command, int exit_code, const std::string& message) {
  std::cerr << "riskplan " << command << ": " << message << std::endl;
  throw CLI::RuntimeError(exit_code);
}

void CheckOutputsAreNotInputs(const std::string& command, const std::vector<NamedPath>& outputs,
                              const std::vector<NamedPath>& inputs) {
  const std::string clash = riskplan::CheckOutputsAreNotInputs(outputs, inputs);
  if (!clash.empty()) Fail(command, kExitBadInput, clash + " (nothing written)");
}

bool ParseCell(std::string_view text, Cell* cell, std::string* error) {
  std::vector<int> v;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string_view part = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    int x = 0;
    const char* end = part.data() + part.size();
    const auto r = std::from_chars(part.data(), end, x);
    if (part.empty() || r.ec != std::errc() || r.ptr != end) {
      if (error) *error = "'" + std::string(text) + "' is not a cell: expected x,y,z (integers)";
      return false;
    }
    v.push_back(x);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (v.size() != 2 && v.size() != 3) {
    if (error) *error = "'" + std::string(text) + "' is not a cell: expected x,y,z (integers)";
    return false;
  }
  *cell = Cell{v[0], v[1], v.size() == 3 ? v[2] : 0};
  return true;
}

CLI::Validator CellValidator() {
  return CLI::Validator(
      [](std::string& text) {
        Cell c;
        std::string error;
        return ParseCell(text, &c, &error) ? std::string() : error;
      },
      "X,Y,Z");
}

std::string FormatNumber(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

}  // namespace riskplan::cli
