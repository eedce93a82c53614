// What summaries are made of (experiment.h): markdown tables, statistics with intervals, and the
// matplotlib scripts that draw the plots.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <sstream>

#include "riskplan/framework/experiment.h"
#include "riskplan/framework/internal/experiment_output.h"
#include "riskplan/framework/plot_runner.h"

// The checked-in plot scripts; set by experiments/CMakeLists.txt.

namespace riskplan::experiments {

std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows) {
  auto escape = [](const std::string& cell) {
    std::string out;
    for (char c : cell) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  std::ostringstream s;
  s << "|";
  for (const auto& h : header) s << " " << escape(h) << " |";
  s << "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) s << "---|";
  s << "\n";
  for (const auto& row : rows) {
    s << "|";
    for (std::size_t i = 0; i < header.size(); ++i) {
      s << " " << (i < row.size() ? escape(row[i]) : std::string()) << " |";
    }
    s << "\n";
  }
  return s.str();
}

std::string FormatFixed(double value, int digits) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  // Very small or large magnitudes in scientific notation, so that "0.00" never hides a value.
  const double magnitude = std::fabs(value);
  if (magnitude != 0.0 && (magnitude < std::pow(10.0, -digits) || magnitude >= 1e9)) {
    std::snprintf(buf, sizeof buf, "%.*e", std::max(digits - 1, 1), value);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", digits, value);
  }
  return buf;
}

namespace {
std::vector<double> Finite(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  return values;
}
}  // namespace

Interval MeanInterval(const std::vector<double>& raw) {
  const std::vector<double> values = Finite(raw);
  Interval interval{std::nan(""), std::nan(""), std::nan("")};
  if (values.empty()) return interval;
  const double n = static_cast<double>(values.size());
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  interval.estimate = interval.low = interval.high = mean;
  if (values.size() < 2) return interval;
  double ss = 0.0;
  for (double v : values) ss += (v - mean) * (v - mean);
  const double half = 1.959964 * std::sqrt(ss / (n - 1.0) / n);
  interval.low = mean - half;
  interval.high = mean + half;
  return interval;
}

Interval WilsonInterval(double successes, double trials) {
  if (!(trials > 0) || !(successes >= 0) || successes > trials)
    return {std::nan(""), std::nan(""), std::nan("")};
  const double n = trials;
  const double p = successes / n;
  const double z = 1.959964, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  return {p, std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Interval ProportionInterval(std::int64_t successes, std::int64_t trials) {
  return WilsonInterval(static_cast<double>(successes), static_cast<double>(trials));
}

std::string FormatInterval(const Interval& interval, int digits) {
  return FormatFixed(interval.estimate, digits) + " [" + FormatFixed(interval.low, digits) + ", " +
         FormatFixed(interval.high, digits) + "]";
}

namespace {
bool plots_enabled = true;
}  // namespace

void SetPlotsEnabled(bool enabled) { plots_enabled = enabled; }

bool RunPlotScript(const std::string& script, const std::vector<std::string>& args) {
  namespace fs = std::filesystem;
  if (!plots_enabled) return false;
  const std::string path = PlotScript(script);
  if (!fs::exists(path)) {
    std::cerr << "riskplan experiment: plot script " << path << " not found; no plot drawn\n";
    return false;
  }
  std::string error;
  if (!RunPython(DefaultPython(), path, args, &error)) {
    std::cerr << "riskplan experiment: " << error
              << "; is python3-matplotlib installed? The CSVs and summary are complete.\n";
    return false;
  }
  return true;
}

}  // namespace riskplan::experiments
