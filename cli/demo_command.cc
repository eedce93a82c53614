// riskplan demo: the main job's short demonstration (`scripts/run.sh` with no
// arguments). One mission in the built-in default world, flown twice on the same goals, camera
// noise and gusts: with the staged pipeline replanning from scratch (1 Hz, as the thesis's
// reference implementation does) and with D* Lite repairing its search on every map update. It
// prints the comparison table (outcome, traversal time, energy, replanning latency median / p95,
// expansions per replan) and writes into --out (default results/demo) what `riskplan experiment
// latency` writes: replans.csv, missions.csv, trajectory.csv, obstacles.csv, summary.md,
// latency.png (CDF of the latency, expansions per replan) and trajectories.png.
//
// It is the latency experiment with the demo's settings, so
//   riskplan experiment latency --planners staged,dstar-lite --goals G --runs 1 --seed S
//       --trajectory-rate 5 --out DIR
// reproduces it. The folder is replaced on every run (the results of the last demo).
#include <filesystem>
#include <iostream>

#include "riskplan/cli/cli_support.h"
#include "riskplan/cli/commands.h"
#include "riskplan/experiments/experiment_list.h"
#include "riskplan/experiments/latency_report.h"

namespace riskplan::cli {
namespace {

namespace fs = std::filesystem;
constexpr const char* kCommand = "demo";

struct DemoArgs {
  std::string out = "results/demo";
  int goals = 5;
  std::uint64_t seed = 1;
  std::string planners = "staged,dstar-lite";
  std::string strategy = "smooth";
};

void RunDemo(const DemoArgs& a) {
  const experiments::Experiment* latency = experiments::FindExperiment("latency");
  if (latency == nullptr) Fail(kCommand, kExitBadInput, "the latency experiment is not built in");
  experiments::ExperimentOptions o;
  o.runs = 1;
  o.seed = a.seed;
  o.out_dir = a.out;
  o.overwrite = true;
  o.progress = true;
  o.parameters = {{"planners", a.planners},
                  {"goals", std::to_string(a.goals)},
                  {"strategy", a.strategy},
                  {"trajectory-rate", "5"}};
  std::string error;
  if (!o.IsValid(&error)) Fail(kCommand, kExitBadInput, error);
  std::cout << "riskplan demo: one " << a.goals << "-goal mission in the default world (strategy "
            << a.strategy << ", seed " << a.seed << "), flown with: " << a.planners << "\n"
            << "(equivalent: riskplan experiment latency --planners " << a.planners << " --goals "
            << a.goals << " --strategy " << a.strategy << " --runs 1 --seed " << a.seed
            << " --trajectory-rate 5 --out " << a.out << " --overwrite)\n"
            << std::flush;
  std::vector<std::string> files;
  try {
    files = experiments::RunExperiment(*latency, o);
  } catch (const experiments::ExperimentError& e) {
    Fail(kCommand, kExitBadInput, e.what());
  }
  const experiments::CsvTable missions =
      experiments::ReadCsvTable((fs::path(a.out) / "missions.csv").string());
  const experiments::CsvTable replans =
      experiments::ReadCsvTable((fs::path(a.out) / "replans.csv").string());
  std::cout << "\n"
            << experiments::PlannerLatencyMarkdown(
                   experiments::SummarisePlanners(missions, replans))
            << "\nLatency is wall clock on this machine (it includes any load); expansions are "
               "exact and repeat for the seed.\n";
  for (const std::string& f : files) std::cout << "wrote " << f << "\n";
}

}  // namespace

void RegisterDemoCommand(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "The main job: one mission in the default world flown with the staged pipeline from "
      "scratch and with D* Lite; prints a comparison table and writes CSVs and plots.");
  cmd->add_option("--out", args->out, "output folder (replaced)");
  cmd->add_option("--goals", args->goals, "goals of the mission")->check(CLI::Range(1, 100));
  cmd->add_option("--seed", args->seed, "master seed (the mission's seed is derived from it)");
  cmd->add_option("--planners", args->planners,
                  "comma-separated planners, of: " + PlannerNames(PlannerUse::kMission));
  cmd->add_option("--strategy", args->strategy, "planner strategy (2d, 3d, risk, prior, smooth)");
  cmd->callback([args] { RunDemo(*args); });
}

}  // namespace riskplan::cli
