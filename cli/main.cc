// build/bin/riskplan: one binary, one subcommand per experiment (cli/commands.h).
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>

#include "riskplan/cli/cli_support.h"
#include "riskplan/cli/commands.h"
#include "riskplan/core/io/temporaries.h"
#include "riskplan/core/memory_budget.h"
#include "riskplan/framework/repeated_messages.h"
#include "riskplan/framework/run_info.h"

namespace {

// Standard output is flushed and checked at the end: a full disk or a closed pipe behind
// `> file` is an error, not a silent loss of the results printed there.
int CheckStandardOutput(int status) {
  std::cout.flush();
  errno = 0;
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  if (!failed) return status;
  const int err = errno;
  std::cerr << "riskplan: cannot write to standard output: "
            << (err != 0 ? std::strerror(err) : "write error") << std::endl;
  return status == 0 ? riskplan::cli::kExitBadInput : status;
}

}  // namespace

int main(int argc, char** argv) {
  // OctoMap reports each out-of-bounds key or ray on std::cerr: a run that hits a bound in a loop
  // shows each kind of such a message a few times, then only their count at the end.
  riskplan::experiments::RepeatedMessageLimit library_messages(std::cerr);
  CLI::App app{
      "riskplan: risk-aware path planning for drones (thesis \"Risk-based Pathfinding for "
      "Drones\"). Exit status: 0 success, 1 not solved / check failed, 2 bad input or an "
      "output that cannot be written, 3 not enough memory, 70 internal error (a defect of "
      "riskplan: please report it with the command line), 100-115 command-line usage errors. "
      "Results appear whole or not at all; --overwrite replaces only a result folder riskplan "
      "wrote, and no output may be the same file as an input. Output files are written only as "
      "regular files: a symbolic link, device or FIFO named as an output is refused, never "
      "replaced or followed.",
      "riskplan"};
  app.require_subcommand(1);
  app.set_version_flag("--version", riskplan::experiments::VersionString());
  app.option_defaults()->always_capture_default();

  double memory_budget_gib = riskplan::kDefaultMemoryBudgetInBytes / (1024.0 * 1024 * 1024);
  app.add_option("--memory-budget", memory_budget_gib,
                 "GiB that one input-sized allocation may take (a map, a voxel grid, a world, the "
                 "runs or flights asked for); larger inputs are refused with the memory they "
                 "would need. Give it before the subcommand")
      ->check(CLI::Range(1e-6, 1e6))
      ->each([](const std::string& text) {
        riskplan::SetMemoryBudgetInBytes(std::stod(text) * 1024.0 * 1024 * 1024);
      });

  riskplan::cli::RegisterScenariosCommand(app);
  riskplan::cli::RegisterPlanCommand(app);
  riskplan::cli::RegisterFlyCommand(app);
  riskplan::cli::RegisterMapCommand(app);
  riskplan::cli::RegisterCalibrateCommand(app);
  riskplan::cli::RegisterNavigateCommand(app);
  riskplan::cli::RegisterExperimentCommand(app);
  riskplan::cli::RegisterDemoCommand(app);

  // Temporaries of the atomic writers are removed on SIGINT / SIGTERM / SIGHUP / SIGPIPE too.
  riskplan::InstallTemporaryCleanup();
  try {
    app.parse(argc, argv);  // runs the chosen subcommand
  } catch (const CLI::ParseError& e) {
    return CheckStandardOutput(app.exit(e));
  } catch (const std::bad_alloc&) {
    std::cerr << "riskplan: not enough memory for this input (nothing written); use smaller "
                 "inputs or options"
              << std::endl;
    return riskplan::cli::kExitOutOfMemory;
  } catch (const std::exception& e) {
    std::cerr << "riskplan: internal error: " << e.what() << std::endl;
    return riskplan::cli::kExitInternal;
  }
  return CheckStandardOutput(0);
}
