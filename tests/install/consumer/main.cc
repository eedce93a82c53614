// Plans on a free 5x5 grid with the installed riskplan package: A* from (0, 0) to (4, 0) over the
// 2-D grid graph with unit distance costs. The optimum is 4 straight moves of cost 1, so cost 4
// and a path of 5 cells; any other answer (or a failed search) exits non-zero.
#include <cmath>
#include <cstdio>
#include <utility>

#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/grid_graph_2d.h"

int main() {
  using riskplan::Cell;
  riskplan::VoxelGrid grid(riskplan::GridGeometry(5, 5, 1, /*resolution_in_meters=*/1.0));
  grid.FillKnown(0.0f);
  const riskplan::DenseRiskMap map(std::move(grid), riskplan::RiskModelOptions{});
  const riskplan::GridGraph2D<riskplan::DenseRiskMap> graph(
      map, riskplan::CostModelOptions::Distance(), /*layer=*/0);
  riskplan::BestFirstSearch search(graph);

  riskplan::SearchQuery query;
  query.start = Cell{0, 0, 0};
  query.goal = Cell{4, 0, 0};
  riskplan::SearchOptions options;
  options.algorithm = riskplan::SearchAlgorithm::kAStar;
  const riskplan::SearchSummary summary = search.Solve(query, options);

  if (summary.status != riskplan::SearchStatus::kSolved) {
    std::fprintf(stderr, "consumer: search failed: %s\n", summary.BriefReport().c_str());
    return 1;
  }
  if (std::abs(summary.cost - 4.0) > 1e-9 || summary.path.size() != 5) {
    std::fprintf(stderr, "consumer: expected cost 4 over 5 cells, got %.17g over %zu: %s\n",
                 summary.cost, summary.path.size(), summary.BriefReport().c_str());
    return 1;
  }
  std::printf("consumer: %s\n", summary.BriefReport().c_str());
  return 0;
}
