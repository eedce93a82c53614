// `riskplan experiment merge`: joins the folders of the shards of one experiment (experiment.h).
#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "experiments/internal/experiment_output.h"

namespace riskplan::experiments {
namespace fs = std::filesystem;

namespace {

struct ShardFolder {
  std::string dir;
  std::map<std::string, CsvTable> tables;  // by table name
  const std::map<std::string, std::string>& meta() const { return tables.begin()->second.meta; }
};

ShardFolder ReadShardFolder(const std::string& dir) {
  if (!fs::is_directory(dir)) throw ExperimentError(dir + ": not a folder");
  ShardFolder folder;
  folder.dir = dir;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".csv") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    CsvTable table = ReadCsvTable(file.string());
    if (!table.meta.count("experiment") || !table.meta.count("shard")) {
      throw ExperimentError(file.string() + ": not a table of riskplan experiment (no '# " +
                            std::string(table.meta.count("experiment") ? "shard" : "experiment") +
                            "' line)");
    }
    if (table.header.empty() || table.header[0] != "run") {
      throw ExperimentError(file.string() + ": the first column is not 'run'");
    }
    folder.tables.emplace(file.stem().string(), std::move(table));
  }
  if (folder.tables.empty()) throw ExperimentError(dir + ": holds no result table (*.csv)");
  // All tables of one folder come from one process: same experiment, seed and shard.
  for (const auto& [name, table] : folder.tables) {
    for (const char* key : {"experiment", "seed", "runs", "shard", "quick"}) {
      const auto a = table.meta.find(key), b = folder.meta().find(key);
      if ((a == table.meta.end()) != (b == folder.meta().end()) ||
          (a != table.meta.end() && a->second != b->second)) {
        throw ExperimentError(table.path + ": '" + key +
                              "' differs from the folder's other tables");
      }
    }
  }
  return folder;
}

// "i/N" -> (i, N)
std::pair<int, int> ParseShard(const std::string& text, const std::string& where) {
  const std::size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      return {std::stoi(text.substr(0, slash)), std::stoi(text.substr(slash + 1))};
    }
  } catch (const std::exception&) {
  }
  throw ExperimentError(where + ": malformed '# shard " + text + "' line");
}

std::map<std::string, std::string> Settings(const std::map<std::string, std::string>& meta) {
  std::map<std::string, std::string> settings;
  for (const auto& [key, value] : meta) {
    if (key == "experiment" || key == "seed" || key == "runs" || key == "quick" ||
        key.rfind("parameter.", 0) == 0) {
      settings[key] = value;
    }
  }
  return settings;
}

}  // namespace

std::vector<std::string> MergeShards(const std::vector<std::string>& shard_dirs,
                                     const std::string& out_dir, bool overwrite) {
  if (shard_dirs.empty()) throw ExperimentError("no shard folders given");
  std::vector<ShardFolder> folders;
  for (const std::string& dir : shard_dirs) folders.push_back(ReadShardFolder(dir));

  const ShardFolder& first = folders.front();
  const std::string name = first.meta().at("experiment");
  const Experiment* experiment = FindExperiment(name);
  if (!experiment) throw ExperimentError(first.dir + ": unknown experiment '" + name + "'");
  const auto settings = Settings(first.meta());
  const int count = ParseShard(first.meta().at("shard"), first.dir).second;
  std::set<int> seen;
  for (const ShardFolder& folder : folders) {
    if (Settings(folder.meta()) != settings) {
      throw ExperimentError(folder.dir + ": not a shard of the same run as " + first.dir +
                            " (experiment, seed, runs, --quick or parameters differ)");
    }
    const auto [index, n] = ParseShard(folder.meta().at("shard"), folder.dir);
    if (n != count) {
      throw ExperimentError(folder.dir + ": shard " + std::to_string(index) + "/" +
                            std::to_string(n) + " is from a split into " + std::to_string(n) +
                            ", " + first.dir + " from a split into " + std::to_string(count));
    }
    if (!seen.insert(index).second) {
      throw ExperimentError(folder.dir + ": shard " + std::to_string(index) + "/" +
                            std::to_string(n) + " is given twice");
    }
    std::set<std::string> a, b;
    for (const auto& [t, _] : folder.tables) a.insert(t);
    for (const auto& [t, _] : first.tables) b.insert(t);
    if (a != b) throw ExperimentError(folder.dir + ": holds other tables than " + first.dir);
  }
  if (static_cast<int>(seen.size()) != count) {
    std::string missing;
    for (int i = 0; i < count; ++i) {
      if (!seen.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    }
    throw ExperimentError("shards " + missing + " of " + std::to_string(count) + " are missing");
  }

  PrepareOutputDir(out_dir, overwrite);
  SetPlotsEnabled(true);
  std::ostringstream header;
  const auto& meta = first.meta();
  auto line = [&](const std::string& key) {
    const auto it = meta.find(key);
    header << "# " << key << " " << (it == meta.end() ? "unknown" : it->second) << "\n";
  };
  header << "# riskplan experiment " << name << "\n";
  for (const char* key : {"version", "git_revision", "host", "cpu", "started_utc", "experiment",
                          "description", "seed", "runs", "quick"}) {
    line(key);
  }
  header << "# shard 0/1\n# merged_from " << count << "\n";
  for (const auto& [key, value] : settings) {
    if (key.rfind("parameter.", 0) == 0) header << "# " << key << " " << value << "\n";
  }

  std::vector<std::string> written;
  for (const auto& [table_name, table] : first.tables) {
    std::set<std::string> timing;
    std::stringstream list(table.meta.count("timing_columns") ? table.meta.at("timing_columns")
                                                              : "");
    for (std::string column; std::getline(list, column, ',');) timing.insert(column);
    std::vector<Column> columns;
    for (const std::string& c : table.header) columns.push_back({c, timing.count(c) > 0});
    std::vector<std::pair<long long, std::vector<std::string>>> rows;
    for (const ShardFolder& folder : folders) {
      const CsvTable& part = folder.tables.at(table_name);
      if (part.header != table.header) {
        throw ExperimentError(part.path + ": columns differ from " + table.path);
      }
      for (const auto& row : part.rows) {
        long long run = 0;
        try {
          run = std::stoll(row[0]);
        } catch (const std::exception&) {
          throw ExperimentError(part.path + ": run '" + row[0] + "' is not an integer");
        }
        rows.emplace_back(run, row);
      }
    }
    std::stable_sort(rows.begin(), rows.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    Table merged(table_name, columns);
    for (auto& [run, row] : rows) {
      for (std::string& cell : row) cell = Table::Cell(cell);
      merged.AddRow(std::move(row));
    }
    written.push_back(WriteTable(out_dir, merged, header.str()));
  }
  for (const std::string& file : WriteSummary(*experiment, out_dir)) written.push_back(file);
  return written;
}

}  // namespace riskplan::experiments
