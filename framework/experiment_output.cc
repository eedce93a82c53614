// The output folder of the experiment framework (internal/experiment_output.h).
#include "riskplan/framework/internal/experiment_output.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "riskplan/core/io/atomic_file.h"

namespace riskplan::experiments {
namespace fs = std::filesystem;

namespace {

void WriteAtomically(const std::string& path, const std::string& text) {
  std::string error;
  if (!WriteFileAtomically(path, text, &error)) throw ExperimentError(error);
}

}  // namespace

void OpenOutputDir(ResultFolder* folder, const std::string& dir, bool overwrite) {
  std::string error;
  if (!folder->Open(dir, overwrite, "--out", &error)) throw ExperimentError(error);
}

void CommitOutputDir(ResultFolder* folder, std::vector<std::string>* written) {
  std::string error;
  for (std::string& file : *written) file = folder->FinalName(file);
  if (!folder->Commit(&error)) throw ExperimentError(error);
}

std::string WriteTable(const std::string& dir, const Table& table, const std::string& header) {
  std::ostringstream s;
  s << header;
  std::string timing;
  for (const Column& c : table.columns()) {
    if (c.timing) timing += (timing.empty() ? "" : ",") + c.name;
  }
  s << "# table " << table.name() << "\n";
  s << "# timing_columns " << timing << "\n";
  for (std::size_t i = 0; i < table.columns().size(); ++i) {
    s << (i ? "," : "") << Table::Cell(table.columns()[i].name);
  }
  s << "\n";
  for (const auto& row : table.rows()) {
    for (std::size_t i = 0; i < row.size(); ++i) s << (i ? "," : "") << row[i];
    s << "\n";
  }
  const std::string path = (fs::path(dir) / (table.name() + ".csv")).string();
  WriteAtomically(path, s.str());
  return path;
}

std::string ReproduceCommand(const std::map<std::string, std::string>& meta) {
  auto get = [&](const std::string& key) {
    const auto it = meta.find(key);
    return it == meta.end() ? std::string() : it->second;
  };
  std::string command = "riskplan experiment " + get("experiment");
  command += " --runs " + get("runs") + " --seed " + get("seed");
  if (get("quick") == "1") command += " --quick";
  for (const auto& [key, value] : meta) {
    if (key.rfind("parameter.", 0) == 0) command += " --" + key.substr(10) + " " + ShellWord(value);
  }
  return command + " --out DIR";
}

std::vector<std::string> WriteSummary(const Experiment& experiment, const std::string& dir,
                                      const std::string& final_dir) {
  SummaryInput input;
  input.out_dir = dir;
  input.final_dir = final_dir;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".csv") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::map<std::string, std::string> meta;
  for (const fs::path& file : files) {
    CsvTable table = ReadCsvTable(file.string());
    const auto it = table.meta.find("experiment");
    if (it == table.meta.end() || it->second != experiment.name) continue;
    if (meta.empty()) meta = table.meta;
    input.tables.emplace(file.stem().string(), std::move(table));
  }
  if (input.tables.empty()) {
    throw ExperimentError(dir + ": no table of experiment " + experiment.name);
  }
  for (const auto& [key, value] : meta) {
    if (key.rfind("parameter.", 0) == 0) input.parameters[key.substr(10)] = value;
  }
  input.seed = std::stoull(meta.count("seed") ? meta["seed"] : "0");
  input.runs = std::stoi(meta.count("runs") ? meta["runs"] : "0");

  const SummaryOutput output = experiment.summarise(input);
  std::ostringstream s;
  s << "# " << experiment.name << "\n\n" << experiment.description << "\n\n";
  s << "Reproduce: `" << ReproduceCommand(meta) << "`";
  if (meta.count("merged_from")) s << " (this folder merges " << meta["merged_from"] << " shards)";
  s << "\n\n";
  s << "Provenance: riskplan " << meta["version"] << ", revision " << meta["git_revision"]
    << ", started " << meta["started_utc"] << " on " << meta["host"] << " (" << meta["cpu"]
    << ").\n\n";
  s << output.markdown;
  if (!output.markdown.empty() && output.markdown.back() != '\n') s << "\n";
  if (!output.claims.empty()) {
    // One table of every claim, with the sample and the test where the experiment states them.
    std::vector<std::vector<std::string>> rows;
    auto or_dash = [](const std::string& text) { return text.empty() ? std::string("-") : text; };
    for (const Claim& c : output.claims)
      rows.push_back({c.claim, c.measured, c.verdict, or_dash(c.sample), or_dash(c.test)});
    s << "\n## Claims\n\n"
      << MarkdownTable({"claim", "measured here", "verdict", "sample", "test"}, rows);
  }
  std::vector<std::string> written;
  bool any_plot = false;
  for (const std::string& plot : output.plots) {
    if (!fs::exists(fs::path(dir) / plot)) continue;
    if (!any_plot) s << "\n## Plots\n\n";
    any_plot = true;
    s << "![" << plot << "](" << plot << ")\n";
    written.push_back((fs::path(dir) / plot).string());
  }
  const std::string path = (fs::path(dir) / "summary.md").string();
  WriteAtomically(path, s.str());
  written.insert(written.begin(), path);
  return written;
}

}  // namespace riskplan::experiments
