// Result tables of the experiment framework: the in-memory Table an experiment fills, and the
// reader of the CSV files it becomes (experiment.h).
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "riskplan/framework/experiment.h"

namespace riskplan::experiments {

Table::Table(std::string name, std::vector<Column> columns)
    : name_(std::move(name)), columns_(std::move(columns)) {}

void Table::AddRow(std::vector<std::string> cells) {
  if (cells.size() != columns_.size()) {
    throw std::logic_error("table " + name_ + ": row has " + std::to_string(cells.size()) +
                           " cells for " + std::to_string(columns_.size()) + " columns");
  }
  rows_.push_back(std::move(cells));
}

std::string Table::Cell(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, result.ptr);
}

std::string Table::Cell(std::int64_t value) { return std::to_string(value); }

std::string Table::Cell(const std::string& value) {
  if (value.find_first_of(",\"\n\r") == std::string::npos) return value;
  std::string quoted = "\"";
  for (char c : value) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void AddRunRow(Table& table, int run, std::vector<std::string> cells) {
  cells.insert(cells.begin(), Table::Cell(run));
  table.AddRow(std::move(cells));
}

namespace {

// Splits one CSV line (RFC 4180 quoting, no embedded newlines). Returns false on a stray quote.
bool SplitCsvLine(const std::string& line, std::vector<std::string>* cells) {
  cells->clear();
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"' && cell.empty()) {
      quoted = true;
    } else if (c == '"') {
      return false;
    } else if (c == ',') {
      cells->push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  if (quoted) return false;
  cells->push_back(cell);
  return true;
}

}  // namespace

CsvTable ReadCsvTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ExperimentError(path + ": cannot open");
  CsvTable table;
  table.path = path;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      const std::string body = line.size() > 2 ? line.substr(2) : "";
      const std::size_t space = body.find(' ');
      const std::string key = body.substr(0, space);
      const std::string value = space == std::string::npos ? "" : body.substr(space + 1);
      if (!key.empty()) table.meta.emplace(key, value);
      continue;
    }
    std::vector<std::string> cells;
    if (!SplitCsvLine(line, &cells)) {
      throw ExperimentError(path + ":" + std::to_string(line_number) + ": unbalanced quote");
    }
    if (table.header.empty()) {
      table.header = std::move(cells);
      continue;
    }
    if (cells.size() != table.header.size()) {
      throw ExperimentError(path + ":" + std::to_string(line_number) + ": " +
                            std::to_string(cells.size()) + " cells, the header has " +
                            std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(cells));
  }
  if (in.bad()) throw ExperimentError(path + ": read error");
  if (table.header.empty()) throw ExperimentError(path + ": no header line (empty table file)");
  return table;
}

int CsvTable::ColumnIndex(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> CsvTable::Strings(const std::string& column) const {
  const int index = ColumnIndex(column);
  if (index < 0) throw ExperimentError(path + ": no column '" + column + "'");
  std::vector<std::string> values;
  values.reserve(rows.size());
  for (const auto& row : rows) values.push_back(row[index]);
  return values;
}

std::vector<double> CsvTable::Numbers(const std::string& column) const {
  const std::vector<std::string> text = Strings(column);
  std::vector<double> values;
  values.reserve(text.size());
  // The data lines follow the comments and the header; report the row's position among them.
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::string& t = text[i];
    double v = 0.0;
    if (t == "nan") {
      v = std::nan("");
    } else if (t == "inf" || t == "-inf") {
      v = t[0] == '-' ? -INFINITY : INFINITY;
    } else {
      const auto result = std::from_chars(t.data(), t.data() + t.size(), v);
      if (result.ec != std::errc() || result.ptr != t.data() + t.size()) {
        throw ExperimentError(path + ": data row " + std::to_string(i + 1) + ", column '" + column +
                              "': '" + t + "' is not a number");
      }
    }
    values.push_back(v);
  }
  return values;
}

}  // namespace riskplan::experiments
