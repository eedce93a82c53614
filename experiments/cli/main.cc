// build/bin/riskplan: one binary, one subcommand per experiment (experiments/cli/commands.h).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "experiments/cli/commands.h"
#include "experiments/run_info.h"

int main(int argc, char** argv) {
  CLI::App app{
      "riskplan: risk-aware path planning for drones (thesis \"Risk-based Pathfinding for "
      "Drones\"). Exit status: 0 success, 1 not solved / check failed, 2 bad input, "
      "100-115 command-line usage errors.",
      "riskplan"};
  app.require_subcommand(1);
  app.set_version_flag("--version", riskplan::experiments::VersionString());
  app.option_defaults()->always_capture_default();

  riskplan::cli::RegisterScenariosCommand(app);
  riskplan::cli::RegisterPlanCommand(app);
  riskplan::cli::RegisterFlyCommand(app);
  riskplan::cli::RegisterMapCommand(app);
  riskplan::cli::RegisterCalibrateCommand(app);
  riskplan::cli::RegisterNavigateCommand(app);
  riskplan::cli::RegisterExperimentCommand(app);
  riskplan::cli::RegisterDemoCommand(app);

  try {
    app.parse(argc, argv);  // runs the chosen subcommand
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "riskplan: internal error: " << e.what() << std::endl;
    return 70;
  }
  return 0;
}
