#include "riskplan/experiments/navigation_3d_report.h"

#include <algorithm>
#include <iomanip>
#include <numeric>
#include <sstream>

#include "riskplan/framework/experiment.h"

namespace riskplan::experiments {
namespace {

double Ratio(double a, double b) { return b > 0.0 ? a / b : 0.0; }

std::string Fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

}  // namespace

std::vector<std::string> Navigation3DColumns() {
  return {"planner",        "baseline",      "outcome",        "moves",         "distance_m",
          "cost_travelled", "replans",       "expansions",     "heap_ops",      "key_updates",
          "rhs_updates",    "changed_cells", "cpu_us_total",   "cpu_us_median", "cpu_us_p95",
          "cpu_us_max",     "wall_us_total", "wall_us_median", "wall_us_p95",   "wall_us_max",
          "mismatches"};
}

std::vector<std::string> Navigation3DCells(const PlannerTrack& t) {
  std::int64_t expansions = 0, heap = 0, keys = 0, rhs = 0, changed = 0;
  for (const ReplanSample& r : t.replans) {
    expansions += r.expansions;
    heap += r.heap_operations;
    keys += r.key_updates;
    rhs += r.rhs_updates;
    changed += r.changed_cells;
  }
  const TimeStats c = CpuTimes(t), w = WallTimes(t);
  auto us = [](double s) { return Table::Cell(s * 1e6); };
  return {std::string(EnumToString(t.planner)),
          std::string(EnumToString(BaselineOf(t.planner))),
          std::string(EnumToString(t.outcome)),
          Table::Cell(t.moves),
          Table::Cell(t.distance_in_meters),
          Table::Cell(t.cost_travelled),
          Table::Cell(static_cast<std::int64_t>(t.replans.size())),
          Table::Cell(expansions),
          Table::Cell(heap),
          Table::Cell(keys),
          Table::Cell(rhs),
          Table::Cell(changed),
          us(c.total),
          us(c.median),
          us(c.p95),
          us(c.max),
          us(w.total),
          us(w.median),
          us(w.p95),
          us(w.max),
          Table::Cell(t.mismatches)};
}

std::vector<RatioRow> ComputeRatios(const std::vector<PlannerAggregate>& planners) {
  std::vector<RatioRow> rows;
  for (const PlannerAggregate& p : planners) {
    RatioRow r;
    r.planner = p;
    r.total_seconds = std::accumulate(p.replan_seconds.begin(), p.replan_seconds.end(), 0.0);
    r.median_seconds = NearestRankPercentile(p.replan_seconds, 0.5);
    r.p95_seconds = NearestRankPercentile(p.replan_seconds, 0.95);
    r.max_seconds = p.replan_seconds.empty()
                        ? 0.0
                        : *std::max_element(p.replan_seconds.begin(), p.replan_seconds.end());
    rows.push_back(std::move(r));
  }
  for (RatioRow& r : rows) {
    for (const RatioRow& b : rows) {
      if (r.planner.baseline.empty() || b.planner.planner != r.planner.baseline) continue;
      r.has_baseline = true;
      r.total_ratio = Ratio(b.total_seconds, r.total_seconds);
      r.median_ratio = Ratio(b.median_seconds, r.median_seconds);
      r.p95_ratio = Ratio(b.p95_seconds, r.p95_seconds);
      r.expansion_ratio = Ratio(static_cast<double>(b.planner.expansions),
                                static_cast<double>(r.planner.expansions));
      r.heap_ratio = Ratio(static_cast<double>(b.planner.heap_operations),
                           static_cast<double>(r.planner.heap_operations));
    }
  }
  return rows;
}

std::vector<std::string> RatioTableHeader() {
  return {"planner",   "baseline", "problems", "reached",      "replans",   "total s",
          "median us", "p95 us",   "max us",   "expansions",   "heap ops",  "mismatches",
          "x total",   "x median", "x p95",    "x expansions", "x heap ops"};
}

std::vector<std::vector<std::string>> RatioTableRows(const std::vector<RatioRow>& rows) {
  std::vector<std::vector<std::string>> out;
  for (const RatioRow& r : rows) {
    const PlannerAggregate& p = r.planner;
    auto x = [&](double v) { return r.has_baseline ? Fixed(v, 2) : std::string("-"); };
    out.push_back({p.planner, r.has_baseline ? p.baseline : "-", std::to_string(p.problems),
                   std::to_string(p.reached), std::to_string(p.replans), Fixed(r.total_seconds, 4),
                   Fixed(r.median_seconds * 1e6, 1), Fixed(r.p95_seconds * 1e6, 1),
                   Fixed(r.max_seconds * 1e6, 1), std::to_string(p.expansions),
                   std::to_string(p.heap_operations), std::to_string(p.mismatches),
                   x(r.total_ratio), x(r.median_ratio), x(r.p95_ratio), x(r.expansion_ratio),
                   x(r.heap_ratio)});
  }
  return out;
}

std::string RatioTableText(const std::vector<RatioRow>& rows) {
  const std::vector<std::string> header = RatioTableHeader();
  const std::vector<std::vector<std::string>> cells = RatioTableRows(rows);
  std::vector<std::size_t> width(header.size());
  for (std::size_t i = 0; i < header.size(); ++i) width[i] = header[i].size();
  for (const auto& row : cells) {
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  std::ostringstream s;
  auto line = [&](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      s << (i ? "  " : "") << (i < 2 ? std::left : std::right)
        << std::setw(static_cast<int>(width[i])) << row[i];
    }
    s << "\n";
  };
  line(header);
  for (const auto& row : cells) line(row);
  s << "(x ...: baseline / planner, higher is better; times: thread CPU per replan)\n";
  return s.str();
}

}  // namespace riskplan::experiments
