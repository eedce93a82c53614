// Helpers shared by the subcommands: exit codes, error reporting, validators for enum names and
// cells, and the CSV number format.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "riskplan/core/enum_names.h"
#include "riskplan/core/io/result_folder.h"
#include "riskplan/core/types.h"
#include "riskplan/planners/planner_registry.h"

namespace riskplan::cli {

// Exit codes of every subcommand (CLI11's own usage errors keep CLI11's codes, 100-115).
inline constexpr int kExitOk = 0;
inline constexpr int kExitNotSolved = 1;    // the search or the check did not succeed
inline constexpr int kExitBadInput = 2;     // unreadable or malformed file, invalid option value,
                                            // an output that cannot be written
inline constexpr int kExitOutOfMemory = 3;  // an allocation failed (std::bad_alloc)
inline constexpr int kExitInternal = 70;    // an unexpected exception: a defect of riskplan

// Prints "riskplan <command>: <message>" on stderr and ends the subcommand with `exit_code`
// (a CLI::RuntimeError that main() turns into the process's exit status).
[[noreturn]] void Fail(const std::string& command, int exit_code, const std::string& message);

// Ends the subcommand with kExitBadInput when an output is the same file as an input (or an
// input lies inside an output folder): riskplan never overwrites what it reads.
void CheckOutputsAreNotInputs(const std::string& command, const std::vector<NamedPath>& outputs,
                              const std::vector<NamedPath>& inputs);

// Checks that an option's text is one of EnumNames<E>; the help text lists the valid values and
// an unknown name gets "unknown <what> 'x' (valid: a, b, c)".
template <class E>
CLI::Validator EnumValidator(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) {
        E value;
        std::string error;
        return EnumFromString(text, &value, &error, what) ? std::string() : error;
      },
      "{" + EnumValidValues<E>() + "}");
}
// Checks that an option's text names a planner offered for `use` (planners/planner_registry.h);
// the help text lists them and an unknown name gets "unknown planner 'x' (valid: a, b, c)".
inline CLI::Validator PlannerValidator(PlannerUse use) {
  return CLI::Validator(
      [use](std::string& text) {
        PlannerKind kind;
        std::string error;
        return PlannerFromString(text, use, &kind, &error) ? std::string() : error;
      },
      "{" + PlannerNames(use) + "}");
}
// Parses a value the validator accepted.
template <class E>
E EnumOf(const std::string& text) {
  E value{};
  EnumFromString(text, &value, nullptr);
  return value;
}

// A cell given as "x,y,z" (or "x,y" for z = 0), integers.
bool ParseCell(std::string_view text, Cell* cell, std::string* error);
CLI::Validator CellValidator();

// Shortest decimal text that reads back to the same double (std::to_chars).
std::string FormatNumber(double value);

}  // namespace riskplan::cli
