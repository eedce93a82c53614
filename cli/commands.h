// The subcommands of build/bin/riskplan. Each lives in its own <name>_command.cc and is added to
// the app by one Register<Name>Command line in main.cc; experiments/CMakeLists.txt picks the file
// up by glob.
#pragma once

namespace CLI {
class App;
}

namespace riskplan::cli {

// riskplan scenarios: a MovingAI scenario file -> CSV of costs vs published optima.
void RegisterScenariosCommand(CLI::App& app);
// riskplan plan: one query on a map with a chosen graph, cost model, risk model and planner.
void RegisterPlanCommand(CLI::App& app);
// riskplan fly: one simulated mission -> flight log, final OctoMap, summary, plots (sim/).
void RegisterFlyCommand(CLI::App& app);
// riskplan map: voxelise worlds, convert maps, statistics, renderings (maps/).
void RegisterMapCommand(CLI::App& app);
// riskplan calibrate: flight logs / records -> fitted p_n and height prior (YAML), intervals,
// calibration table, reliability plot (calibration/README.md).
void RegisterCalibrateCommand(CLI::App& app);

// riskplan navigate: unknown-terrain navigation on a MovingAI 2-D map with any subset of the
// replanning searches; CSV per scenario x planner and ratios against repeated A*.
void RegisterNavigateCommand(CLI::App& app);

// riskplan experiment: list, run (optionally one shard) and merge the experiments of
// experiments/experiment_list.h.
void RegisterExperimentCommand(CLI::App& app);

// riskplan demo: the main job's demonstration (one mission, staged from scratch vs D* Lite).
void RegisterDemoCommand(CLI::App& app);

}  // namespace riskplan::cli
