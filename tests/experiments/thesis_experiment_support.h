// Helpers for the thesis-experiment tests: run an experiment's quick configuration into a fresh
// temporary folder and read its tables back.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "riskplan/experiments/experiment_list.h"
#include "riskplan/framework/experiment.h"

namespace riskplan::experiments::testing {

// Runs `name` with --quick (runs, seed and parameter overrides as given) into a new folder under
// the test's temporary directory; returns the tables by name.
inline std::map<std::string, CsvTable> RunQuick(const std::string& name, std::uint64_t seed,
                                                int runs,
                                                std::map<std::string, std::string> parameters = {},
                                                std::string* out_dir = nullptr) {
  const Experiment* e = FindExperiment(name);
  EXPECT_NE(e, nullptr) << name;
  if (e == nullptr) return {};
  static int counter = 0;
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) /
      ("thesis_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(++counter));
  std::filesystem::remove_all(dir);
  ExperimentOptions o;
  o.runs = runs;
  o.seed = seed;
  o.quick = true;
  o.progress = false;
  o.overwrite = true;
  o.out_dir = dir.string();
  o.parameters = std::move(parameters);
  RunExperiment(*e, o);
  std::map<std::string, CsvTable> tables;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".csv") {
      tables.emplace(entry.path().stem().string(), ReadCsvTable(entry.path().string()));
    }
  }
  if (out_dir) *out_dir = dir.string();
  return tables;
}

// Runs the shard's runs of `name` (--quick) in memory, without writing files or drawing plots;
// returns copies of the tables.
inline std::map<std::string, Table> RunInMemory(
    const std::string& name, std::uint64_t seed, int runs,
    std::map<std::string, std::string> parameters = {}) {
  const Experiment* e = FindExperiment(name);
  EXPECT_NE(e, nullptr) << name;
  if (e == nullptr) return {};
  ExperimentOptions o;
  o.runs = runs;
  o.seed = seed;
  o.quick = true;
  o.progress = false;
  o.parameters = std::move(parameters);
  o.out_dir = ::testing::TempDir();  // required by the options; nothing is written
  ExperimentContext ctx(*e, o);
  e->run(ctx);
  std::map<std::string, Table> tables;
  for (const auto& [table_name, table] : ctx.tables()) tables.emplace(table_name, *table);
  return tables;
}

// Every column not marked timing must be equal cell for cell.
inline void ExpectSameNonTimingColumns(const Table& a, const Table& b) {
  ASSERT_EQ(a.columns().size(), b.columns().size());
  ASSERT_EQ(a.rows().size(), b.rows().size()) << a.name();
  for (std::size_t c = 0; c < a.columns().size(); ++c) {
    ASSERT_EQ(a.columns()[c].name, b.columns()[c].name);
    if (a.columns()[c].timing) continue;
    for (std::size_t r = 0; r < a.rows().size(); ++r) {
      ASSERT_EQ(a.rows()[r][c], b.rows()[r][c])
          << a.name() << " row " << r << " column " << a.columns()[c].name;
    }
  }
}

// The column `name` of an in-memory table as numbers.
inline std::vector<double> Numbers(const Table& t, const std::string& name) {
  std::size_t c = 0;
  while (c < t.columns().size() && t.columns()[c].name != name) ++c;
  EXPECT_LT(c, t.columns().size()) << t.name() << " has no column " << name;
  std::vector<double> out;
  if (c == t.columns().size()) return out;
  for (const auto& row : t.rows()) out.push_back(std::stod(row[c]));
  return out;
}

// Every column not listed in the file's "# timing_columns" line must be equal cell for cell.
inline void ExpectSameNonTimingColumns(const CsvTable& a, const CsvTable& b) {
  ASSERT_EQ(a.header, b.header);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const auto it = a.meta.find("timing_columns");
  const std::string timing = it == a.meta.end() ? "" : "," + it->second + ",";
  for (std::size_t c = 0; c < a.header.size(); ++c) {
    if (timing.find("," + a.header[c] + ",") != std::string::npos) continue;
    for (std::size_t r = 0; r < a.rows.size(); ++r) {
      ASSERT_EQ(a.rows[r][c], b.rows[r][c]) << a.path << " row " << r << " column " << a.header[c];
    }
  }
}

}  // namespace riskplan::experiments::testing
