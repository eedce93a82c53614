// The output folder of an experiment run or merge (experiment.h): checks before anything runs,
// atomic table files, and the summary written from the tables alone.
#pragma once

#include <string>
#include <vector>

#include "riskplan/core/io/result_folder.h"
#include "riskplan/framework/experiment.h"
#include "riskplan/framework/shell_word.h"

namespace riskplan::experiments {

// Opens the result folder `dir` (core/io/result_folder.h: written into a temporary folder,
// moved into place whole by Commit(); only a folder riskplan wrote is replaced, and only with
// `overwrite`). Throws ExperimentError with the reason when `dir` may not be used.
void OpenOutputDir(ResultFolder* folder, const std::string& dir, bool overwrite);
// Commits `folder` and turns the paths in `written` (under its temporary) into their final names.
void CommitOutputDir(ResultFolder* folder, std::vector<std::string>* written);

// Writes dir/<table>.csv atomically: `header` (comment lines), "# timing_columns a,b", the
// column names and the rows. Returns the path. Throws ExperimentError on I/O errors.
std::string WriteTable(const std::string& dir, const Table& table, const std::string& header);

// Reads every dir/*.csv of `experiment`, runs its summarise step and writes dir/summary.md
// (title, description, the command that reproduces it, provenance, the body, the claims table,
// links to the plots). Returns the files written. `final_dir` is the folder's name once committed.
std::vector<std::string> WriteSummary(const Experiment& experiment, const std::string& dir,
                                      const std::string& final_dir);

// Whether RunPlotScript draws (ExperimentOptions::plots of the experiment being run).
void SetPlotsEnabled(bool enabled);

// The command line that reproduces the run recorded in `meta` (a table's header).
std::string ReproduceCommand(const std::map<std::string, std::string>& meta);

}  // namespace riskplan::experiments
