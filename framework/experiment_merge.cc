// `riskplan experiment merge`: joins the folders of the shards of one experiment (experiment.h).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "riskplan/framework/internal/experiment_output.h"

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

bool IsNumber(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

// A row's run index as an integer, or an error naming the file and row.
long long RunOf(const CsvTable& part, std::size_t row) {
  const std::string& text = part.rows[row][0];
  std::size_t used = 0;
  long long run = -1;
  try {
    run = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw ExperimentError(part.path + ": data row " + std::to_string(row + 1) + ": run '" + text +
                          "' is not an integer");
  }
  return run;
}

// Every row of the shard's tables is one of its own runs (r % count == index, 0 <= r < runs),
// and every one of its runs has a row in some table.
void CheckShardRuns(const ShardFolder& folder, int index, int count, long long runs) {
  std::set<long long> present;
  for (const auto& [name, part] : folder.tables) {
    for (std::size_t r = 0; r < part.rows.size(); ++r) {
      const long long run = RunOf(part, r);
      if (run < 0 || run >= runs) {
        throw ExperimentError(part.path + ": data row " + std::to_string(r + 1) + ": run " +
                              std::to_string(run) + " is outside 0.." + std::to_string(runs - 1) +
                              " (the run has " + std::to_string(runs) + " runs)");
      }
      if (run % count != index) {
        throw ExperimentError(
            part.path + ": data row " + std::to_string(r + 1) + ": run " + std::to_string(run) +
            " belongs to shard " + std::to_string(run % count) + "/" + std::to_string(count) +
            ", not to this shard " + std::to_string(index) + "/" + std::to_string(count));
      }
      present.insert(run);
    }
  }
  for (long long run = index; run < runs; run += count) {
    if (!present.count(run)) {
      throw ExperimentError(folder.dir + ": shard " + std::to_string(index) + "/" +
                            std::to_string(count) + " has no row of its run " +
                            std::to_string(run));
    }
  }
}

}  // namespace

std::vector<std::string> MergeShards(const std::vector<std::string>& shard_dirs,
                                     const std::string& out_dir, bool overwrite,
                                     bool allow_revision_mismatch) {
  if (shard_dirs.empty()) throw ExperimentError("no shard folders given");
  std::vector<ShardFolder> folders;
  for (const std::string& dir : shard_dirs) folders.push_back(ReadShardFolder(dir));

  const ShardFolder& first = folders.front();
  const std::string name = first.meta().at("experiment");
  const Experiment* experiment = FindExperiment(name);
  if (!experiment) throw ExperimentError(first.dir + ": unknown experiment '" + name + "'");
  const auto settings = Settings(first.meta());
  const int count = ParseShard(first.meta().at("shard"), first.dir).second;
  long long runs = 0;
  try {
    runs = std::stoll(first.meta().count("runs") ? first.meta().at("runs") : "");
  } catch (const std::exception&) {
    throw ExperimentError(first.dir + ": no valid '# runs' line");
  }
  auto meta_value = [](const ShardFolder& f, const std::string& key) {
    const auto it = f.meta().find(key);
    return it == f.meta().end() ? std::string("unknown") : it->second;
  };
  std::set<std::string> revisions;
  std::set<int> seen;
  for (const ShardFolder& folder : folders) {
    if (Settings(folder.meta()) != settings) {
      throw ExperimentError(folder.dir + ": not a shard of the same run as " + first.dir +
                            " (experiment, seed, runs, --quick or parameters differ)");
    }
    if (meta_value(folder, "version") != meta_value(first, "version")) {
      throw ExperimentError(folder.dir + ": written by riskplan " + meta_value(folder, "version") +
                            ", " + first.dir + " by riskplan " + meta_value(first, "version") +
                            "; shards of different versions are not merged");
    }
    revisions.insert(meta_value(folder, "git_revision"));
    if (revisions.size() > 1 && !allow_revision_mismatch) {
      throw ExperimentError(folder.dir + ": git revision " + meta_value(folder, "git_revision") +
                            " differs from " + first.dir + "'s " +
                            meta_value(first, "git_revision") +
                            "; pass --allow-revision-mismatch to merge them anyway (it is "
                            "recorded in the merged tables)");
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
    if (index >= 0 && index < n) CheckShardRuns(folder, index, n, runs);
  }
  if (static_cast<int>(seen.size()) != count) {
    std::string missing;
    for (int i = 0; i < count; ++i) {
      if (!seen.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
    }
    throw ExperimentError("shards " + missing + " of " + std::to_string(count) + " are missing");
  }

  ResultFolder folder;
  OpenOutputDir(&folder, out_dir, overwrite);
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
  if (revisions.size() > 1) {
    std::string list;
    for (const std::string& r : revisions) list += (list.empty() ? "" : ",") + r;
    header << "# git_revision_mismatch " << list << "\n";
  }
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
    // Columns keep their types: in each shard a column is numeric when every non-empty value is
    // a number ("nan" and "inf" count, as the writers print them), text when one is not; shards
    // must agree, so text that slipped into a numeric column is found in whichever shard it is.
    std::vector<int> kind(table.header.size(), -1);  // -1 no value yet, 0 text, 1 numeric
    std::vector<std::string> kind_from(table.header.size());
    for (const ShardFolder& folder : folders) {
      const CsvTable& part = folder.tables.at(table_name);
      if (part.header != table.header) {
        throw ExperimentError(part.path + ": columns differ from " + table.path);
      }
      for (std::size_t c = 1; c < table.header.size(); ++c) {
        int here = -1;
        std::size_t text_row = 0;
        for (std::size_t r = 0; r < part.rows.size(); ++r) {
          const std::string& v = part.rows[r][c];
          if (v.empty()) continue;
          if (!IsNumber(v)) {
            here = 0;
            text_row = r;
            break;
          }
          here = 1;
        }
        if (here < 0) continue;
        if (kind[c] < 0) {
          kind[c] = here;
          kind_from[c] = part.path;
        } else if (kind[c] != here) {
          const bool text_here = here == 0;
          throw ExperimentError(part.path + ": column '" + table.header[c] + "' is " +
                                (text_here ? "text here (data row " + std::to_string(text_row + 1) +
                                                 ": '" + part.rows[text_row][c] + "')"
                                           : "numeric here") +
                                " but " + (text_here ? "numeric" : "text") + " in " + kind_from[c]);
        }
      }
      for (std::size_t r = 0; r < part.rows.size(); ++r) {
        rows.emplace_back(RunOf(part, r), part.rows[r]);
      }
    }
    std::stable_sort(rows.begin(), rows.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    Table merged(table_name, columns);
    for (auto& [run, row] : rows) {
      for (std::string& cell : row) cell = Table::Cell(cell);
      merged.AddRow(std::move(row));
    }
    written.push_back(WriteTable(folder.temp_path(), merged, header.str()));
  }
  for (const std::string& file : WriteSummary(*experiment, folder.temp_path(), folder.path())) {
    written.push_back(file);
  }
  CommitOutputDir(&folder, &written);
  return written;
}

}  // namespace riskplan::experiments
