// The change feed's contract on every graph: when one cell's risk changes, every vertex whose
// outgoing edges (targets or costs) changed is named by ForEachSourceAffectedByCell -- the
// incremental searches re-examine exactly those.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "tests/support/graph_cases.h"

namespace riskplan {
namespace {

template <class Graph>
std::vector<std::pair<VertexId, double>> Successors(const Graph& g, VertexId u) {
  std::vector<std::pair<VertexId, double>> out;
  g.ForEachSuccessor(u, [&](VertexId v, double c) { out.push_back({v, c}); });
  std::sort(out.begin(), out.end());
  return out;
}

template <class Case>
class AffectedSources : public ::testing::Test {};
using Cases = ::testing::Types<testing::Case2D, testing::Case3D<Connectivity::k6>,
                               testing::Case3D<Connectivity::k10>,
                               testing::Case3D<Connectivity::k18>,
                               testing::Case3D<Connectivity::k26>, testing::CasePose>;
TYPED_TEST_SUITE(AffectedSources, Cases);

TYPED_TEST(AffectedSources, EveryVertexWhoseEdgesChangedIsNamed) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    DenseRiskMap map = testing::RandomMap(TypeParam::MapOptions(), seed);
    auto graph = TypeParam::Make(map);
    std::mt19937_64 rng(seed);
    const GridGeometry& geo = map.geometry();
    for (int k = 0; k < 10; ++k) {
      Cell c{static_cast<int>(rng() % geo.nx()), static_cast<int>(rng() % geo.ny()),
             static_cast<int>(rng() % geo.nz())};
      if (!graph->ContainsCell(c)) c.z = 0;
      std::vector<std::vector<std::pair<VertexId, double>>> before;
      for (VertexId u = 0; u < graph->NumVertices(); ++u) before.push_back(Successors(*graph, u));
      const CellId id = geo.Id(c);
      map.SetKnown(id, map.IsKnown(id) && map.grid().Occupancy(id) > 0.5f ? 0.0f : 1.0f);
      const std::vector<CellId> changed = map.Finalize();
      std::set<VertexId> named;
      for (CellId cc : changed) {
        graph->ForEachSourceAffectedByCell(cc, [&](VertexId u) { named.insert(u); });
      }
      for (VertexId u = 0; u < graph->NumVertices(); ++u) {
        if (Successors(*graph, u) != before[static_cast<std::size_t>(u)]) {
          ASSERT_TRUE(named.count(u)) << "vertex " << u << " at " << ToString(graph->CellOf(u))
                                      << " changed its edges but was not named (seed " << seed
                                      << ")";
        }
      }
    }
  }
}

}  // namespace
}  // namespace riskplan
