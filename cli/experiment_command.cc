// riskplan experiment: the experiments of experiments/experiment_list.h.
//   riskplan experiment list                       one line per experiment
//   riskplan experiment NAME --out DIR [options]   runs it (or one shard) into DIR
//   riskplan experiment merge DIR... --out DIR     joins the shards' folders
// Each experiment is a subcommand of its own, so `riskplan experiment NAME --help` lists its
// parameters with their defaults.
#include <iostream>
#include <memory>

#include "riskplan/cli/cli_support.h"
#include "riskplan/cli/commands.h"
#include "riskplan/experiments/experiment_list.h"

namespace riskplan::cli {
namespace {

using experiments::Experiment;
using experiments::ExperimentError;
using experiments::ExperimentOptions;
using experiments::ParameterSpec;

struct ExperimentArgs {
  ExperimentOptions options;
  std::string shard = "0/1";
  bool no_progress = false;
  bool no_plots = false;
  std::map<std::string, std::string> values;  // parameter name -> text as given
};

bool ParseShard(const std::string& text, int* index, int* count) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    *index = std::stoi(text.substr(0, slash), &a);
    *count = std::stoi(text.substr(slash + 1), &b);
    return a == slash && b == text.size() - slash - 1;
  } catch (const std::exception&) {
    return false;
  }
}

void RunOne(const Experiment& experiment, ExperimentArgs& args, CLI::App& sub) {
  const std::string command = "experiment " + experiment.name;
  ExperimentOptions options = args.options;
  if (!ParseShard(args.shard, &options.shard_index, &options.shard_count)) {
    Fail(command, kExitBadInput, "--shard '" + args.shard + "': expected i/N, e.g. 0/4");
  }
  options.progress = !args.no_progress;
  options.plots = !args.no_plots;
  for (const ParameterSpec& spec : experiment.parameters) {
    if (sub.get_option("--" + spec.name)->count() > 0) {
      options.parameters[spec.name] = args.values[spec.name];
    }
  }
  std::string error;
  if (!options.IsValid(&error)) Fail(command, kExitBadInput, error);
  try {
    const std::vector<std::string> files = experiments::RunExperiment(experiment, options);
    for (const std::string& f : files) std::cout << "wrote " << f << "\n";
    if (options.shard_count > 1) {
      std::cout << "shard " << options.shard_index << "/" << options.shard_count
                << " done; join the shards with: riskplan experiment merge DIR... --out DIR\n";
    }
  } catch (const ExperimentError& e) {
    Fail(command, kExitBadInput, e.what());
  }
}

void AddExperiment(CLI::App& parent, const Experiment& experiment) {
  CLI::App* sub = parent.add_subcommand(experiment.name, experiment.description);
  auto args = std::make_shared<ExperimentArgs>();
  sub->add_option("--out", args->options.out_dir, "folder for the CSVs, summary.md and plots")
      ->required();
  sub->add_option("--runs", args->options.runs,
                  "number of runs (0: " + std::to_string(experiment.default_runs) + ", or " +
                      std::to_string(experiment.quick_runs) + " with --quick)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--seed", args->options.seed, "master seed; run r uses a seed derived from it");
  sub->add_option("--shard", args->shard,
                  "do only shard i of N (runs r with r % N == i); merge the folders afterwards");
  sub->add_flag("--quick", args->options.quick, "a small, fast configuration (tests, demos)");
  sub->add_flag("--overwrite", args->options.overwrite, "replace results already in --out");
  sub->add_flag("--no-progress", args->no_progress, "no progress line on a terminal");
  sub->add_flag("--no-plots", args->no_plots, "write the CSVs and summary.md but draw no plots");
  for (const ParameterSpec& spec : experiment.parameters) {
    args->values[spec.name] = spec.default_value;
    static constexpr const char* kTypeNames[] = {"INT", "FLOAT", "TEXT", "BOOL"};
    sub->add_option("--" + spec.name, args->values[spec.name], spec.help)
        ->type_name(kTypeNames[static_cast<int>(spec.type)]);
  }
  sub->callback([&experiment, args, sub] { RunOne(experiment, *args, *sub); });
}

}  // namespace

void RegisterExperimentCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "experiment",
      "Run an experiment (thesis reproductions, static vs dynamic search) into a folder of "
      "self-describing CSVs, summary.md and plots; split it into shards and merge them.");
  // An unknown name is taken as this positional, so the message can name it and list the known
  // experiments (CLI11 alone would say only that a subcommand is required).
  cmd->require_subcommand(0, 1);
  auto unknown = std::make_shared<std::string>();
  cmd->add_option("name", *unknown, "an experiment (riskplan experiment list names them)");
  cmd->callback([cmd, unknown] {
    if (!cmd->get_subcommands().empty()) return;
    std::string known = "list, merge";
    for (const Experiment& e : experiments::AllExperiments()) known += ", " + e.name;
    Fail("experiment", kExitBadInput,
         (unknown->empty() ? std::string("name an experiment")
                           : "unknown experiment '" + *unknown + "'") +
             " (known: " + known + ")");
  });

  CLI::App* list = cmd->add_subcommand("list", "name every experiment, one line each");
  list->callback([] {
    for (const Experiment& e : experiments::AllExperiments()) {
      std::cout << e.name << std::string(e.name.size() < 16 ? 16 - e.name.size() : 1, ' ')
                << e.description << "\n";
    }
  });

  CLI::App* merge = cmd->add_subcommand("merge", "join shard folders of one run into --out");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto overwrite = std::make_shared<bool>(false);
  merge->add_option("shards", *dirs, "the shards' output folders")->required();
  merge->add_option("--out", *out, "folder for the merged CSVs, summary.md and plots")->required();
  merge->add_flag("--overwrite", *overwrite, "replace results already in --out");
  auto allow_revision_mismatch = std::make_shared<bool>(false);
  merge->add_flag("--allow-revision-mismatch", *allow_revision_mismatch,
                  "merge shards built from different git revisions (recorded in the merged "
                  "tables as '# git_revision_mismatch'); version and settings must still agree");
  merge->callback([dirs, out, overwrite, allow_revision_mismatch] {
    try {
      for (const std::string& f :
           experiments::MergeShards(*dirs, *out, *overwrite, *allow_revision_mismatch)) {
        std::cout << "wrote " << f << "\n";
      }
    } catch (const ExperimentError& e) {
      Fail("experiment merge", kExitBadInput, e.what());
    }
  });

  for (const Experiment& e : experiments::AllExperiments()) AddExperiment(*cmd, e);
}

}  // namespace riskplan::cli
