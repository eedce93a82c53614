// Every planner of the framework, by name: what it is (its traits) and where it may be used. The
// factories that build them are in planners/planner_factory.h; the CLI, the simulator's
// policies, the navigation agents and the experiments choose planners only through these two
// files, and the contract test (tests/planners/planner_contract_test.cc) runs every entry on
// every graph.
//
// To add a planner: write its header, add its PlannerKind value, its row in kPlanners below and
// its case in planner_factory.h (planners/README.md, "Add a planner").
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "riskplan/core/enum_names.h"

namespace riskplan {

enum class GraphKind { k2D, kCell, kPose };
template <>
struct EnumNames<GraphKind> {
  static constexpr std::array<std::pair<GraphKind, std::string_view>, 3> kNames{
      {{GraphKind::k2D, "2d"}, {GraphKind::kCell, "cell"}, {GraphKind::kPose, "pose"}}};
};

enum class PlannerKind {
  kDijkstra,
  kAStar,
  kWeightedAStar,
  kGreedy,
  kBidirectional,  // bidirectional A* (Dijkstra with --heuristic off is not offered separately)
  kSafest,         // Dijkstra on -log(1 - r) weights (thesis ch. 3.2)
  kBackwardAStar,  // A* from the goal, from scratch on every replan
  kDStarLite,
  kAdaptiveAStar,   // GAA*: heuristic reuse
  kMultipathAStar,  // MPGAA*: heuristic and path reuse
  kAraStar,         // anytime, from scratch per replan
  kAnytimeDStar,    // anytime and incremental
  kStaged,          // the thesis's pipeline (Algorithm 3) on its own cell and pose graphs
};

// Bit set of GraphKind values.
using GraphSet = unsigned;
constexpr GraphSet GraphBit(GraphKind g) { return 1u << static_cast<unsigned>(g); }
inline constexpr GraphSet kAllGraphs =
    GraphBit(GraphKind::k2D) | GraphBit(GraphKind::kCell) | GraphBit(GraphKind::kPose);

struct PlannerTraits {
  PlannerKind kind;
  std::string_view name;
  // One query on a map, from scratch (Planner<Map>, planners/planner.h).
  bool one_shot;
  // D* Lite's interface (Solve, MoveStart, NotifyCellsChanged): MakeReplanningPlanner.
  bool replanning;
  // A replan reuses the previous search's work (otherwise it searches from scratch).
  bool incremental;
  // Bounded-suboptimal answers first, improved while the budget lasts.
  bool anytime;
  // The graphs it searches. `own_graphs`: it builds them itself on the caller's map (from the
  // caller's graph it takes only the map and the cost model).
  GraphSet graphs;
  bool own_graphs;
  // The objective it imposes on the cost model, if any (safest: -log(1 - r) weights).
  bool safest_objective;
  std::string_view summary;
};

// Every planner, in the order the names are listed in messages and help texts.
inline constexpr std::array<PlannerTraits, 13> kPlanners{{
    // kind, name, one_shot, replanning, incremental, anytime, graphs, own_graphs, safest
    {PlannerKind::kDijkstra, "dijkstra", true, false, false, false, kAllGraphs, false, false,
     "uniform-cost search"},
    {PlannerKind::kAStar, "astar", true, true, false, false, kAllGraphs, false, false,
     "A*; replanning: forward A* from scratch on every replan"},
    {PlannerKind::kWeightedAStar, "weighted-astar", true, false, false, false, kAllGraphs, false,
     false, "A* with the heuristic weighted by alpha (cost within alpha of the optimum)"},
    {PlannerKind::kGreedy, "greedy", true, false, false, false, kAllGraphs, false, false,
     "greedy best-first search on the heuristic alone"},
    {PlannerKind::kBidirectional, "bidirectional", true, false, false, false, kAllGraphs, false,
     false, "bidirectional A* (Pohl's cardinality rule)"},
    {PlannerKind::kSafest, "safest", true, false, false, false, kAllGraphs, false, true,
     "Dijkstra on -log(1 - r) weights: the path most likely to survive"},
    {PlannerKind::kBackwardAStar, "backward-astar", false, true, false, false, kAllGraphs, false,
     false, "A* from the goal, from scratch on every replan"},
    {PlannerKind::kDStarLite, "dstar-lite", false, true, true, false, kAllGraphs, false, false,
     "D* Lite: repairs the previous search after map changes"},
    {PlannerKind::kAdaptiveAStar, "adaptive-astar", false, true, true, false, kAllGraphs, false,
     false, "generalised adaptive A*: reuses the heuristic learned by earlier searches"},
    {PlannerKind::kMultipathAStar, "mpgaa", false, true, true, false, kAllGraphs, false, false,
     "multipath adaptive A*: reuses heuristics and the previous path"},
    {PlannerKind::kAraStar, "ara", false, true, false, true, kAllGraphs, false, false,
     "ARA*: the anytime schedule, from scratch on every replan"},
    {PlannerKind::kAnytimeDStar, "anytime-dstar", false, true, true, true, kAllGraphs, false, false,
     "Anytime D*: the anytime schedule, repaired after map changes"},
    {PlannerKind::kStaged, "staged", true, true, false, true,
     GraphBit(GraphKind::kCell) | GraphBit(GraphKind::kPose), true, false,
     "the staged pipeline: decreasing alpha on the cell graph, then the pose graph"},
}};

}  // namespace riskplan

template <>
struct riskplan::EnumNames<riskplan::PlannerKind> {
  static constexpr auto kNames = [] {
    std::array<std::pair<PlannerKind, std::string_view>, kPlanners.size()> names{};
    for (std::size_t i = 0; i < kPlanners.size(); ++i) {
      names[i] = {kPlanners[i].kind, kPlanners[i].name};
    }
    return names;
  }();
};

namespace riskplan {

// Where a planner is asked for: each use accepts the planners that offer what it needs.
enum class PlannerUse {
  kOneShot,        // one query on a map (plan, scenarios, the static searches of the experiments)
  kReplanOnGraph,  // D* Lite's interface on the caller's graph (the 2-D navigation agent)
  kReplan,         // D* Lite's interface, also planners with their own graphs (the 3-D agent)
  kMission,        // a mission's policy: one-shot planners replan at a fixed rate, the others on
                   // every map update (a name that is both, "astar", is the one-shot one)
};

constexpr const PlannerTraits& TraitsOf(PlannerKind kind) {
  for (const PlannerTraits& t : kPlanners) {
    if (t.kind == kind) return t;
  }
  return kPlanners[0];  // unreachable: every kind has a row (checked below)
}

constexpr bool Offers(const PlannerTraits& t, PlannerUse use) {
  switch (use) {
    case PlannerUse::kOneShot:
      return t.one_shot;
    case PlannerUse::kReplanOnGraph:
      return t.replanning && !t.own_graphs;
    case PlannerUse::kReplan:
      return t.replanning;
    case PlannerUse::kMission:
      return t.one_shot || t.replanning;
  }
  return false;
}
constexpr bool Offers(PlannerKind kind, PlannerUse use) { return Offers(TraitsOf(kind), use); }

// The names a use accepts, comma-separated, in kPlanners order (kMission: the one-shot planners
// first, then the others).
std::string PlannerNames(PlannerUse use);
// Parses a planner name for `use`; on failure writes
// "unknown <what> 'text' (valid: <PlannerNames(use)>)" into *error (when not null).
bool PlannerFromString(std::string_view text, PlannerUse use, PlannerKind* kind, std::string* error,
                       std::string_view what = "planner");

namespace internal {
constexpr bool EveryKindHasOneRow() {
  for (std::size_t i = 0; i < kPlanners.size(); ++i) {
    if (static_cast<std::size_t>(kPlanners[i].kind) != i) return false;
  }
  return true;
}
static_assert(EveryKindHasOneRow(), "kPlanners lists each PlannerKind once, in enum order");
}  // namespace internal

}  // namespace riskplan
