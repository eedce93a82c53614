// The output folder of an experiment run or merge (experiment.h): checks before anything runs,
// atomic table files, and the summary written from the tables alone.
#pragma once

#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace riskplan::experiments {

// Creates `dir` if needed. Refuses (ExperimentError) when it already holds results (*.csv or
// summary.md) and `overwrite` is false, so that nothing already saved is lost by accident.
void PrepareOutputDir(const std::string& dir, bool overwrite);

// Writes dir/<table>.csv atomically: `header` (comment lines), "# timing_columns a,b", the
// column names and the rows. Returns the path. Throws ExperimentError on I/O errors.
std::string WriteTable(const std::string& dir, const Table& table, const std::string& header);

// Reads every dir/*.csv of `experiment`, runs its summarise step and writes dir/summary.md
// (title, description, the command that reproduces it, provenance, the body, the claims table,
// links to the plots). Returns the files written.
std::vector<std::string> WriteSummary(const Experiment& experiment, const std::string& dir);

// `text` as one shell word: unchanged when it is plain, else single-quoted.
std::string ShellWord(const std::string& text);

// Whether RunPlotScript draws (ExperimentOptions::plots of the experiment being run).
void SetPlotsEnabled(bool enabled);

// The command line that reproduces the run recorded in `meta` (a table's header).
std::string ReproduceCommand(const std::map<std::string, std::string>& meta);

}  // namespace riskplan::experiments
