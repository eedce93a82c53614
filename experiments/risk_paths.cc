#include "riskplan/experiments/risk_paths.h"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace riskplan::experiments {

double ExpectedFailures(std::span<const double> risks) {
  double sum = 0.0;
  for (double r : risks) sum += r;
  return sum;
}

double FailureProbability(std::span<const double> risks) {
  double log_survival = 0.0;
  for (double r : risks) log_survival += std::log1p(-r);
  return -std::expm1(log_survival);
}

double FailureProbabilityLowerBound(double expected_failures) {
  return -std::expm1(-expected_failures);
}

int GridEdgeCount(int n) { return 2 * n * (n - 1); }

std::vector<std::vector<int>> CornerToCornerSimplePaths(int n) {
  if (n < 2 || n > 5) {
    throw std::invalid_argument("grid size " + std::to_string(n) + " must be in [2, 5]");
  }
  auto horizontal = [n](int x, int y) { return y * (n - 1) + x; };              // (x,y)-(x+1,y)
  auto vertical = [n](int x, int y) { return n * (n - 1) + x * (n - 1) + y; };  // (x,y)-(x,y+1)
  std::vector<std::vector<int>> paths;
  std::vector<char> visited(static_cast<std::size_t>(n * n), 0);
  std::vector<int> edges;
  std::function<void(int, int)> walk = [&](int x, int y) {
    if (x == n - 1 && y == n - 1) {
      paths.push_back(edges);
      return;
    }
    const int dx[4] = {1, 0, -1, 0};
    const int dy[4] = {0, 1, 0, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= n || ny >= n) continue;
      char& seen = visited[static_cast<std::size_t>(ny * n + nx)];
      if (seen) continue;
      const int edge = dy[k] == 0 ? horizontal(std::min(x, nx), y) : vertical(x, std::min(y, ny));
      seen = 1;
      edges.push_back(edge);
      walk(nx, ny);
      edges.pop_back();
      seen = 0;
    }
  };
  visited[0] = 1;
  walk(0, 0);
  return paths;
}

ObjectiveComparison CompareObjectives(const std::vector<std::vector<int>>& paths,
                                      std::span<const double> edge_risk, GridObjective objective,
                                      double lambda) {
  const bool with_distance = objective == GridObjective::kDistanceAndRisk;
  const double weight = with_distance ? lambda : 1.0;
  ObjectiveComparison c;
  double best_e = std::numeric_limits<double>::infinity();
  double best_p = best_e;
  std::vector<double> risks;
  std::vector<double> fp(paths.size());
  std::vector<double> rp(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    risks.clear();
    for (int e : paths[i]) risks.push_back(edge_risk[static_cast<std::size_t>(e)]);
    const double length = with_distance ? static_cast<double>(paths[i].size()) : 0.0;
    const double re = ExpectedFailures(risks);
    rp[i] = FailureProbability(risks);
    const double fe = length + weight * re;
    fp[i] = length + weight * rp[i];
    if (fe < best_e) {
      best_e = fe;
      c.expected_path = static_cast<int>(i);
      c.expected_path_re = re;
    }
    if (fp[i] < best_p) {
      best_p = fp[i];
      c.probability_path = static_cast<int>(i);
    }
  }
  if (c.expected_path < 0) return c;
  const auto e = static_cast<std::size_t>(c.expected_path);
  const auto p = static_cast<std::size_t>(c.probability_path);
  c.expected_path_rp = rp[e];
  c.probability_path_rp = rp[p];
  c.probability_difference = rp[e] - rp[p];
  c.objective_regret = fp[e] - fp[p];
  return c;
}

}  // namespace riskplan::experiments
