// The experiment framework behind `riskplan experiment NAME|list|merge`: an experiment
// is a named set of independent runs (run 0..runs-1, each with its own seed derived from the
// master seed and the run index, so sharding never changes a run), that appends rows to CSV
// tables, and a summary step that reads only the (possibly merged) CSV tables back and writes
// summary.md and plots. Because the summary sees nothing but the CSVs, a merge of shards yields
// the same summary as an unsharded run with the same seeds.
//
// Adding an experiment: one experiments/<name>_experiment.cc defining `Experiment Make<Name>()`,
// plus one line each in experiments/experiment_list.h and experiments/experiment_list.cc (the
// glob in experiments/CMakeLists.txt picks the file up). An explicit list rather than static
// registrars, because the linker drops unreferenced objects of a static library.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "riskplan/core/statistics.h"

namespace riskplan::experiments {

// One parameter of an experiment, exposed as `--<name>` on its command line and written into
// every result file. Values are kept as text and parsed on use (ExperimentContext::Int/...).
struct ParameterSpec {
  enum class Type { kInt, kDouble, kString, kBool };
  std::string name;  // lower-case, dashes: "sensor-radius"
  Type type = Type::kString;
  std::string default_value;  // text, e.g. "10"
  std::string help;
};

// A CSV column. Timing columns (wall-clock measurements) are the only ones allowed to differ
// between two runs with the same seed; the merge test compares every other column exactly.
struct Column {
  std::string name;
  bool timing = false;
};

// Rows of one CSV table, kept in memory while the experiment runs and written atomically at
// the end (no half-written file on error). Every row starts with the run index.
class Table {
 public:
  Table(std::string name, std::vector<Column> columns);
  const std::string& name() const { return name_; }
  const std::vector<Column>& columns() const { return columns_; }
  // Appends a row; `cells` must have one entry per column (numbers formatted by Cell()).
  void AddRow(std::vector<std::string> cells);
  const std::vector<std::vector<std::string>>& rows() const { return rows_; }

  static std::string Cell(double value);  // shortest round-trip decimal; "nan" / "inf"
  static std::string Cell(std::int64_t value);
  static std::string Cell(int value) { return Cell(static_cast<std::int64_t>(value)); }
  static std::string Cell(const std::string& value);  // quoted if it holds , " or newline

 private:
  std::string name_;
  std::vector<Column> columns_;
  std::vector<std::vector<std::string>> rows_;
};

// A table read back from a result file: the header comments as key -> value, and the cells.
struct CsvTable {
  std::string path;
  std::map<std::string, std::string> meta;  // "# key value" lines (first occurrence wins)
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int ColumnIndex(const std::string& name) const;  // -1 if absent
  // The column as numbers; throws std::runtime_error naming file, line and column on bad text.
  std::vector<double> Numbers(const std::string& column) const;
  std::vector<std::string> Strings(const std::string& column) const;
};
// Reads a result CSV; throws std::runtime_error with "file:line: message" on malformed input.
CsvTable ReadCsvTable(const std::string& path);

class ExperimentContext;

// What the summary step gets: the output folder and the complete tables by name.
struct SummaryInput {
  std::string out_dir;    // where to write now (a temporary folder, result_folder.h)
  std::string final_dir;  // the folder's name once the run is complete (for provenance text)
  std::map<std::string, CsvTable> tables;
  std::map<std::string, std::string> parameters;  // as recorded in the files
  std::uint64_t seed = 0;
  int runs = 0;
};

// What the summary step produces: the markdown body (the framework adds the title, the command
// and the provenance), and the claims table rows of a thesis reproduction.
struct Claim {
  Claim(std::string claim_text, std::string measured_text, std::string verdict_text,
        std::string sample_text = "", std::string test_text = "")
      : claim(std::move(claim_text)),
        measured(std::move(measured_text)),
        verdict(std::move(verdict_text)),
        sample(std::move(sample_text)),
        test(std::move(test_text)) {}
  std::string claim;     // the thesis's statement, with chapter / figure
  std::string measured;  // what was measured here, with intervals where runs are random
  std::string verdict;   // "holds", "does not hold", "partly", "not testable here"
  std::string sample;    // the sample behind the figure ("40 missions"), when stated
  std::string test;      // the test and the range checked, when stated
};
struct SummaryOutput {
  std::string markdown;
  std::vector<Claim> claims;
  std::vector<std::string> plots;  // file names written into out_dir (for the summary's links)
};

struct Experiment {
  std::string name;         // "strategies"
  std::string description;  // one line, for `riskplan experiment list`
  int default_runs = 1;
  int quick_runs = 1;  // --quick: a small, fast configuration for tests and demonstrations
  std::vector<ParameterSpec> parameters;
  // Performs the runs of this shard (context.MyRuns()), filling the context's tables. Throws
  // ExperimentError for bad input (reported as such, exit 2); anything else is an internal error.
  std::function<void(ExperimentContext&)> run;
  // Reads the complete tables and writes plots into input.out_dir; returns the summary.
  std::function<SummaryOutput(const SummaryInput&)> summarise;
};

// Bad input or an impossible configuration: the message names the field or file.
class ExperimentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ExperimentOptions {
  int runs = 0;  // 0: the experiment's default (or quick_runs with quick)
  std::uint64_t seed = 1;
  int shard_index = 0;  // this process does runs r with r % shard_count == shard_index
  int shard_count = 1;
  std::string out_dir;
  bool quick = false;
  bool overwrite = false;  // replace existing results in out_dir (else refuse)
  bool progress = true;    // progress lines on stderr when it is a terminal
  bool plots = true;       // false: RunPlotScript draws nothing (tests, batch runs without Python)
  std::map<std::string, std::string> parameters;  // overrides of the declared defaults

  bool IsValid(std::string* error) const;
};

class Progress;

class ExperimentContext {
 public:
  ExperimentContext(const Experiment& experiment, const ExperimentOptions& options);
  ~ExperimentContext();

  const Experiment& experiment() const { return experiment_; }
  const ExperimentOptions& options() const { return options_; }
  int runs() const { return runs_; }
  bool quick() const { return options_.quick; }
  // The runs of this shard, ascending.
  std::vector<int> MyRuns() const;
  // A seed for run `run` that depends only on the master seed and the run index (splitmix64).
  std::uint64_t RunSeed(int run) const;

  // Parameter values (declared default unless overridden); throw ExperimentError naming the
  // parameter if its text does not parse as the declared type.
  std::int64_t Int(const std::string& name) const;
  double Double(const std::string& name) const;
  std::string String(const std::string& name) const;
  bool Bool(const std::string& name) const;
  const std::map<std::string, std::string>& parameters() const { return parameters_; }

  // Creates (first call) or returns the table `name` (file <name>.csv). The first column is
  // always "run", added by the framework: pass the other columns.
  Table& table(const std::string& name, const std::vector<Column>& columns);
  Table& table(const std::string& name);  // an existing table
  const std::map<std::string, std::unique_ptr<Table>>& tables() const { return tables_; }

  // Progress: call once per finished run (or unit of work out of `total_units`).
  void SetWorkUnits(std::int64_t total_units);
  void UnitDone(std::int64_t units = 1);

  // The comment header for result files: run info, experiment, seed, runs, shard, parameters.
  std::string HeaderComment() const;

 private:
  const Experiment& experiment_;
  ExperimentOptions options_;
  std::string started_utc_;  // when the context was made, i.e. the runs started
  int runs_ = 1;
  std::map<std::string, std::string> parameters_;
  std::map<std::string, std::unique_ptr<Table>> tables_;
  std::unique_ptr<Progress> progress_;
};

// Adds a row whose first cell is the run index.
void AddRunRow(Table& table, int run, std::vector<std::string> cells);

// The registry (experiment_list.cc).
const std::vector<Experiment>& AllExperiments();  // sorted by name
const Experiment* FindExperiment(const std::string& name);

// Runs an experiment: the runs of the shard, then the CSVs (atomically) into out_dir, then —
// when the shard is the whole experiment — the summary (summary.md, plots). Returns the files
// written. Throws ExperimentError on bad options or input.
std::vector<std::string> RunExperiment(const Experiment& experiment,
                                       const ExperimentOptions& options);
// Joins shard folders into out_dir: checks that they are shards of one experiment with the same
// version, git revision, seed, runs and parameters, that together they cover every shard exactly
// once, that each shard holds exactly its own runs (r % N == i, r < runs) and that a column
// numeric in one shard is numeric in all; concatenates the rows ordered by run, and writes the
// summary. `allow_revision_mismatch` accepts shards of different revisions and records them in
// a "# git_revision_mismatch" line. Throws ExperimentError naming the file.
std::vector<std::string> MergeShards(const std::vector<std::string>& shard_dirs,
                                     const std::string& out_dir, bool overwrite,
                                     bool allow_revision_mismatch = false);

// Draws plots with experiments/plots/<script> (matplotlib, /usr/bin/python3 or python3 on PATH):
// `args` are passed through. Returns false (and prints why on stderr) if Python or matplotlib is
// missing or the script fails: plots are optional, CSVs and the summary are not.
// Draws nothing (and returns false) while the running experiment has ExperimentOptions::plots off.
bool RunPlotScript(const std::string& script, const std::vector<std::string>& args);

// Markdown helpers for summaries.
std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows);
std::string FormatFixed(double value, int digits);
// Mean and a 95 % interval of the mean (normal approximation) and of a proportion (Wilson), for
// the summaries' claim tables; Median and Percentile (nearest rank) are core/statistics.h's.
using riskplan::Median;
using riskplan::Percentile;
struct Interval {
  double estimate = 0.0, low = 0.0, high = 0.0;
};
Interval MeanInterval(const std::vector<double>& values);
Interval ProportionInterval(std::int64_t successes, std::int64_t trials);
// The same Wilson interval for counts that may be fractional (scaled counts, see verdict.h).
Interval WilsonInterval(double successes, double trials);
std::string FormatInterval(const Interval& interval, int digits);  // "0.12 [0.08, 0.16]"

}  // namespace riskplan::experiments
