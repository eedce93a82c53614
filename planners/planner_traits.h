// What a planner is, as the registry (planners/planner_registry.h) records it: its name, the forms
// it offers (one-shot, replanning), whether a replan reuses work, whether it is anytime, and the
// graphs it searches. Each planner's descriptor carries its traits as `kTraits`
// (planners/planner_hooks.h).
#pragma once

#include <array>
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

// Bit set of GraphKind values.
using GraphSet = unsigned;
constexpr GraphSet GraphBit(GraphKind g) { return 1u << static_cast<unsigned>(g); }
inline constexpr GraphSet kAllGraphs =
    GraphBit(GraphKind::k2D) | GraphBit(GraphKind::kCell) | GraphBit(GraphKind::kPose);

struct PlannerTraits {
  std::string_view name;
  // One query on a map, from scratch (Planner<Map>, planners/planner.h).
  bool one_shot = false;
  // D* Lite's interface (Solve, MoveStart, NotifyCellsChanged): MakeReplanningPlanner.
  bool replanning = false;
  // A replan reuses the previous search's work (otherwise it searches from scratch).
  bool incremental = false;
  // Bounded-suboptimal answers first, improved while the budget lasts.
  bool anytime = false;
  // The graphs it searches. `own_graphs`: it builds them itself on the caller's map (from the
  // caller's graph it takes only the map and the cost model).
  GraphSet graphs = kAllGraphs;
  bool own_graphs = false;
  // The objective it imposes on the cost model, if any (safest: -log(1 - r) weights).
  bool safest_objective = false;
  std::string_view summary;
};

// Where a planner is asked for: each use accepts the planners that offer what it needs.
enum class PlannerUse {
  kOneShot,        // one query on a map (plan, scenarios, the static searches of the experiments)
  kReplanOnGraph,  // D* Lite's interface on the caller's graph (the 2-D navigation agent)
  kReplan,         // D* Lite's interface, also planners with their own graphs (the 3-D agent)
  kMission,        // a mission's policy: one-shot planners replan at a fixed rate, the others on
                   // every map update (a name that is both, "astar", is the one-shot one)
};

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

}  // namespace riskplan
