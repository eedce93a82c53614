// The experiment framework's runner (experiment.h): options, the context an experiment fills,
// progress lines, and writing the tables and the summary into the output folder.
#include "riskplan/framework/experiment.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "riskplan/core/memory_budget.h"
#include "riskplan/framework/internal/experiment_output.h"
#include "riskplan/framework/run_info.h"

namespace riskplan::experiments {
namespace fs = std::filesystem;

// The least memory a run takes in the result tables (one row of a few numbers, as text).
constexpr double kBytesPerRunRow = 256.0;

bool ExperimentOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (runs < 0) return fail("--runs must be >= 1 (0 means the experiment's default)");
  if (shard_count < 1) return fail("--shard i/N needs N >= 1");
  if (shard_index < 0 || shard_index >= shard_count) {
    return fail("--shard i/N needs 0 <= i < N (got " + std::to_string(shard_index) + "/" +
                std::to_string(shard_count) + ")");
  }
  if (out_dir.empty()) return fail("--out is required: the folder for the results");
  return true;
}

// Progress on stderr when it is a terminal: done / total, elapsed, estimated remaining.
class Progress {
 public:
  Progress(std::string name, bool enabled)
      : name_(std::move(name)), enabled_(enabled && ::isatty(STDERR_FILENO) == 1) {}
  ~Progress() {
    if (printed_) std::fputc('\n', stderr);
  }
  void SetTotal(std::int64_t total) { total_ = total; }
  void Done(std::int64_t units) {
    done_ += units;
    if (!enabled_) return;
    const auto now = Clock::now();
    if (printed_ && now - last_ < std::chrono::milliseconds(250) && done_ < total_) return;
    last_ = now;
    printed_ = true;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double remaining =
        done_ > 0 && total_ > done_ ? elapsed * static_cast<double>(total_ - done_) / done_ : 0.0;
    std::fprintf(stderr, "\r%s: %lld/%lld done, %s elapsed, ~%s remaining   ", name_.c_str(),
                 static_cast<long long>(done_), static_cast<long long>(total_),
                 FormatClock(elapsed).c_str(), FormatClock(remaining).c_str());
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  static std::string FormatClock(double seconds) {
    const long s = std::lround(seconds);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
  }
  std::string name_;
  bool enabled_;
  bool printed_ = false;
  std::int64_t total_ = 0, done_ = 0;
  Clock::time_point start_ = Clock::now(), last_{};
};

namespace {

bool ParseBool(const std::string& text, bool* value) {
  if (text == "1" || text == "true" || text == "yes" || text == "on") return *value = true, true;
  if (text == "0" || text == "false" || text == "no" || text == "off") return *value = false, true;
  return false;
}

// Checks a parameter's text against its declared type; empty on success.
std::string CheckParameter(const ParameterSpec& spec, const std::string& text) {
  std::size_t used = 0;
  try {
    switch (spec.type) {
      case ParameterSpec::Type::kInt:
        (void)std::stoll(text, &used);
        break;
      case ParameterSpec::Type::kDouble: {
        const double v = std::stod(text, &used);
        if (!std::isfinite(v)) return "--" + spec.name + ": '" + text + "' is not finite";
        break;
      }
      case ParameterSpec::Type::kBool: {
        bool b;
        return ParseBool(text, &b) ? "" : "--" + spec.name + ": '" + text + "' is not a boolean";
      }
      case ParameterSpec::Type::kString:
        return "";
    }
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    return "--" + spec.name + ": '" + text + "' is not " +
           (spec.type == ParameterSpec::Type::kInt ? "an integer" : "a number");
  }
  return "";
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

ExperimentContext::ExperimentContext(const Experiment& experiment, const ExperimentOptions& options)
    : experiment_(experiment),
      options_(options),
      started_utc_(CurrentRunInfo("riskplan experiment").started_utc) {
  std::string error;
  if (!options.IsValid(&error)) throw ExperimentError(error);
  runs_ = options.runs > 0 ? options.runs
                           : (options.quick ? experiment.quick_runs : experiment.default_runs);
  if (runs_ < 1) throw ExperimentError(experiment.name + ": the number of runs must be >= 1");
  // At least a row of each table per run (a few hundred bytes) is held until the end.
  if (const std::string over =
          CheckMemoryBudget(static_cast<double>(runs_) / options.shard_count * kBytesPerRunRow,
                            "--runs " + std::to_string(runs_));
      !over.empty()) {
    throw ExperimentError(over);
  }
  for (const ParameterSpec& spec : experiment.parameters) {
    parameters_[spec.name] = spec.default_value;
  }
  for (const auto& [name, value] : options.parameters) {
    if (!parameters_.count(name)) {
      throw ExperimentError(experiment.name + " has no parameter --" + name);
    }
    parameters_[name] = value;
  }
  for (const ParameterSpec& spec : experiment.parameters) {
    std::string& text = parameters_[spec.name];
    const std::string problem = CheckParameter(spec, text);
    if (!problem.empty()) throw ExperimentError(problem);
    // A boolean is recorded as true or false whichever spelling was given (yes, on, 1, ...), so
    // that summaries and merges that read the recorded text agree with what the run flew.
    if (bool b = false; spec.type == ParameterSpec::Type::kBool && ParseBool(text, &b)) {
      text = b ? "true" : "false";
    }
  }
  progress_ = std::make_unique<Progress>(experiment.name, options.progress);
  progress_->SetTotal(static_cast<std::int64_t>(MyRuns().size()));
}

ExperimentContext::~ExperimentContext() = default;

std::vector<int> ExperimentContext::MyRuns() const {
  std::vector<int> runs;
  for (int r = options_.shard_index; r < runs_; r += options_.shard_count) runs.push_back(r);
  return runs;
}

std::uint64_t ExperimentContext::RunSeed(int run) const {
  return SplitMix64(SplitMix64(options_.seed) ^ static_cast<std::uint64_t>(run));
}

std::int64_t ExperimentContext::Int(const std::string& name) const {
  return std::stoll(String(name));
}
double ExperimentContext::Double(const std::string& name) const { return std::stod(String(name)); }
bool ExperimentContext::Bool(const std::string& name) const {
  bool value = false;
  ParseBool(String(name), &value);
  return value;
}
std::string ExperimentContext::String(const std::string& name) const {
  const auto it = parameters_.find(name);
  if (it == parameters_.end()) {
    throw std::logic_error(experiment_.name + " reads undeclared parameter " + name);
  }
  return it->second;
}

Table& ExperimentContext::table(const std::string& name, const std::vector<Column>& columns) {
  auto it = tables_.find(name);
  if (it != tables_.end()) return *it->second;
  std::vector<Column> all{{"run", false}};
  all.insert(all.end(), columns.begin(), columns.end());
  return *tables_.emplace(name, std::make_unique<Table>(name, std::move(all))).first->second;
}

Table& ExperimentContext::table(const std::string& name) {
  auto it = tables_.find(name);
  if (it == tables_.end()) throw std::logic_error("no table " + name + " created yet");
  return *it->second;
}

void ExperimentContext::SetWorkUnits(std::int64_t total_units) { progress_->SetTotal(total_units); }
void ExperimentContext::UnitDone(std::int64_t units) { progress_->Done(units); }

std::string ExperimentContext::HeaderComment() const {
  std::ostringstream s;
  // The header is written after the runs: only the start time is from before them.
  RunInfo info = CurrentRunInfo("riskplan experiment " + experiment_.name);
  info.started_utc = started_utc_;
  s << RunInfoComment(info);
  s << "# experiment " << experiment_.name << "\n"
    << "# description " << experiment_.description << "\n"
    << "# seed " << options_.seed << "\n"
    << "# runs " << runs_ << "\n"
    << "# quick " << (options_.quick ? 1 : 0) << "\n"
    << "# shard " << options_.shard_index << "/" << options_.shard_count << "\n";
  for (const auto& [name, value] : parameters_) s << "# parameter." << name << " " << value << "\n";
  return s.str();
}

std::vector<std::string> RunExperiment(const Experiment& experiment,
                                       const ExperimentOptions& options) {
  ExperimentContext context(experiment, options);  // validates the options and parameters
  // Everything goes into a temporary folder that replaces --out whole at the end.
  ResultFolder folder;
  OpenOutputDir(&folder, options.out_dir, options.overwrite);
  SetPlotsEnabled(options.plots);
  experiment.run(context);
  if (context.tables().empty()) {
    throw ExperimentError(experiment.name + ": the runs produced no table");
  }
  const std::string header = context.HeaderComment();
  std::vector<std::string> written;
  for (const auto& [name, table] : context.tables()) {
    written.push_back(WriteTable(folder.temp_path(), *table, header));
  }
  if (options.shard_count == 1) {
    for (const std::string& file : WriteSummary(experiment, folder.temp_path(), folder.path())) {
      written.push_back(file);
    }
  }
  CommitOutputDir(&folder, &written);
  return written;
}

}  // namespace riskplan::experiments
