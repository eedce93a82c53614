// The property every replanning search must have: after any seeded random sequence of
// map changes and start moves along the path, its answer agrees with a fresh search on the current
// map -- equal cost (1e-9 relative) for exact results, within the reported bound for bounded
// ones -- its status matches the fresh search's, and its path is valid on the current graph.
//
// A planner here has D* Lite's interface: Solve(), MoveStart(cell, heading),
// NotifyCellsChanged(cells), query().
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "riskplan/planners/internal/endpoints.h"
#include "tests/support/change_sequences.h"
#include "tests/support/graph_cases.h"

namespace riskplan::testing {

template <class Graph>
int HeadingOfVertex(VertexId v) {
  if constexpr (Graph::kHasHeadings) {
    return Graph::HeadingOf(v);
  } else {
    (void)v;
    return kAnyHeading;
  }
}

struct SequenceStats {
  int repairs = 0;
  int nontrivial = 0;  // repairs after a change that expanded at least one vertex
  std::map<SearchStatus, int> outcomes;

  void Record(::testing::Test& /*test*/) const {
    ::testing::Test::RecordProperty("repairs", repairs);
    ::testing::Test::RecordProperty("nontrivial_repairs", nontrivial);
    for (const auto& [status, n] : outcomes) {
      ::testing::Test::RecordProperty(std::string(EnumToString(status)), n);
    }
  }
  // Most repairs should have had work to do (MPGAA* often has none: it walks onto its old path).
  void ExpectCoverage(int min_nontrivial_percent = 25) const {
    EXPECT_GT(100 * nontrivial, min_nontrivial_percent * repairs) << "too few repairs did any work";
    auto it = outcomes.find(SearchStatus::kSolved);
    EXPECT_TRUE(it != outcomes.end() && it->second > repairs / 2);
  }
};

// Runs one change sequence of `steps` repairs. `make(graph, query, rng)` returns an initialised
// planner; `check(planner)` may verify internal invariants after every Solve.
template <class Case, class Make, class Check>
void RunReplanningSequence(std::uint64_t seed, int steps, Make&& make, Check&& check,
                           SequenceStats* stats) {
  using Graph = typename Case::Graph;
  DenseRiskMap map = RandomMap(Case::MapOptions(), seed);
  auto graph = Case::Make(map);
  std::mt19937_64 rng(seed * 104729 + 17);
  SearchQuery q;
  q.start = RandomEnterableCell(*graph, rng);
  q.goal = RandomEnterableCell(*graph, rng);
  if (Graph::kHasHeadings && rng() % 2 == 0) q.start_heading = static_cast<int>(rng() % 10);
  auto planner = make(*graph, q, rng);
  std::vector<Cell> path;
  std::vector<VertexId> vertices;
  for (int step = 0; step <= steps; ++step) {
    if (step > 0) {
      // Move one or two steps along the last path, then sense around the new start.
      if (path.size() > 1 && rng() % 3 != 0) {
        const std::size_t k = std::min<std::size_t>(path.size() - 1, 1 + rng() % 2);
        planner->MoveStart(path[k], HeadingOfVertex<Graph>(vertices[k]));
      }
      const int count = 1 + static_cast<int>(rng() % 6);
      planner->NotifyCellsChanged(
          RandomChanges(*graph, map, rng, count, planner->query().start, path));
    }
    const SearchQuery cur = planner->query();
    const SearchSummary s = planner->Solve();
    ++stats->repairs;
    ++stats->outcomes[s.status];
    if (step > 0 && s.expansions > 0) ++stats->nontrivial;
    SCOPED_TRACE("seed " + std::to_string(seed) + " step " + std::to_string(step) + ": " +
                 s.BriefReport());
    check(*planner);
    // The fresh search's status: the endpoint checks every search makes, then the oracle.
    SearchSummary f;
    double oracle = std::numeric_limits<double>::infinity();
    if (internal::ValidateQuery(*graph, cur, &f)) {
      oracle = FreshCost(*graph, cur.start, cur.start_heading, cur.goal);
      f.status = std::isinf(oracle) ? SearchStatus::kNoPath : SearchStatus::kSolved;
    }
    EXPECT_EQ(s.status, f.status) << f.message;
    if (s.status != SearchStatus::kSolved) {
      path.clear();
      vertices.clear();
      if (f.status == SearchStatus::kInvalidStart) break;  // the drone would stop here
      continue;
    }
    if (s.quality == ResultQuality::kExact) {
      EXPECT_TRUE(RelativelyEqual(s.cost, oracle)) << s.cost << " vs oracle " << oracle;
    } else {
      ASSERT_EQ(s.quality, ResultQuality::kBoundedSuboptimal);
      EXPECT_GE(s.suboptimality_bound, 1.0);
      EXPECT_LE(s.cost, s.suboptimality_bound * oracle * (1.0 + 1e-9) + 1e-9)
          << "bound " << s.suboptimality_bound << ", oracle " << oracle;
      EXPECT_GE(s.cost, oracle * (1.0 - 1e-9) - 1e-9);
    }
    ExpectValidPath(*graph, s, cur.start, cur.start_heading, cur.goal);
    if (::testing::Test::HasFailure()) return;
    path = s.path;
    vertices = s.vertices;
    if (s.path.size() == 1) break;  // at the goal
  }
}

// A graph case on a smaller random map: cheaper oracles, so more sequences per second, and small
// maps make blocked starts, enclosed goals and path switches frequent.
template <class Base, int kNx, int kNy, int kNz>
struct SmallMap : Base {
  static RandomMapOptions MapOptions() { return RiskyMapOptions(kNx, kNy, kNz); }
};
using Small2D = SmallMap<Case2D, 14, 14, 1>;
using Small3D10 = SmallMap<Case3D<Connectivity::k10>, 6, 6, 4>;
using Small3D26 = SmallMap<Case3D<Connectivity::k26>, 6, 6, 4>;
using SmallPose = SmallMap<CasePose, 6, 6, 3>;

// Unit distance costs on sparse obstacles: exact cost ties everywhere (octile paths are highly
// degenerate), which is where floating-point noise in the keys bites.
inline RandomMapOptions TieHeavyMapOptions(int nx, int ny, int nz) {
  RandomMapOptions o;
  o.nx = nx;
  o.ny = ny;
  o.nz = nz;
  o.blocked_fraction = 0.12;
  o.unknown_fraction = 0.2;
  return o;
}
template <class Base, int kNx, int kNy, int kNz>
struct TieHeavy {
  using Graph = typename Base::Graph;
  static RandomMapOptions MapOptions() { return TieHeavyMapOptions(kNx, kNy, kNz); }
  static std::unique_ptr<Graph> Make(const DenseRiskMap& m) {
    CostModelOptions unit = CostModelOptions::Distance();
    if constexpr (Graph::kHasHeadings) {
      unit.turn = TurnCosts::Quadratic(1.0);
      return std::make_unique<Graph>(m, unit);
    } else if constexpr (requires(const Graph& g) { g.layer(); }) {
      return std::make_unique<Graph>(m, unit, 0);
    } else {
      return std::make_unique<Graph>(m, unit, Connectivity::k26);
    }
  }
};
using TieHeavy2D = TieHeavy<Case2D, 24, 24, 1>;
using TieHeavy3D26 = TieHeavy<Case3D<Connectivity::k26>, 8, 8, 4>;
using TieHeavyPose = TieHeavy<CasePose, 8, 8, 3>;

inline auto NoCheck() {
  return [](const auto&) {};
}

}  // namespace riskplan::testing
