// Every planner of the framework, by name: what it is (its traits) and where it may be used. Each
// planner is a descriptor (planners/planner_hooks.h) with its traits and its factory hooks; the
// list below is the one place that registers it. PlannerKind, kPlanners and the factories of
// planners/planner_factory.h are derived from that list; the CLI, the simulator's policies, the
// navigation agents and the experiments choose planners only through these files, and the
// contract test (tests/planners/planner_contract_test.cc) runs every entry on every graph.
//
// To add a planner: write its header with its descriptor, include it here and add its row to
// RISKPLAN_PLANNERS (planners/README.md, "Add a planner").
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>

#include "riskplan/core/enum_names.h"
#include "riskplan/planners/builtin_planners.h"
#include "riskplan/planners/planner_traits.h"

// Every planner, one row each: X(its PlannerKind value, its descriptor), in the order the names
// are listed in messages and help texts.
#define RISKPLAN_PLANNERS(X)                \
  X(kDijkstra, DijkstraPlanner)             \
  X(kAStar, AStarPlanner)                   \
  X(kWeightedAStar, WeightedAStarPlanner)   \
  X(kGreedy, GreedyPlanner)                 \
  X(kBidirectional, BidirectionalPlanner)   \
  X(kSafest, SafestPlanner)                 \
  X(kBackwardAStar, BackwardAStarPlanner)   \
  X(kDStarLite, DStarLitePlanner)           \
  X(kAdaptiveAStar, AdaptiveAStarPlanner)   \
  X(kMultipathAStar, MultipathAStarPlanner) \
  X(kAraStar, AraStarPlanner)               \
  X(kAnytimeDStar, AnytimeDStarPlanner)     \
  X(kStaged, StagedPlanner)

namespace riskplan {

// A list of planner descriptors: the registry's, or a test's own.
template <class... Planners>
struct PlannerList {
  static constexpr std::size_t kSize = sizeof...(Planners);
};

namespace internal {
template <class Ignored, class... Planners>
struct ListAfterFirst {
  using type = PlannerList<Planners...>;
};
}  // namespace internal

#define RISKPLAN_PLANNER_KIND(kind, descriptor) kind,
#define RISKPLAN_PLANNER_TYPE(kind, descriptor) , descriptor
// The registered planners' handles, in list order (the index of the planner in the list).
enum class PlannerKind { RISKPLAN_PLANNERS(RISKPLAN_PLANNER_KIND) };
using RegisteredPlanners =
    internal::ListAfterFirst<void RISKPLAN_PLANNERS(RISKPLAN_PLANNER_TYPE)>::type;
#undef RISKPLAN_PLANNER_KIND
#undef RISKPLAN_PLANNER_TYPE

template <class... Planners>
constexpr std::array<PlannerTraits, sizeof...(Planners)> TraitsOfList(PlannerList<Planners...>) {
  return {Planners::kTraits...};
}

// Every planner's traits, indexed by PlannerKind.
inline constexpr auto kPlanners = TraitsOfList(RegisteredPlanners{});

constexpr PlannerKind KindAt(std::size_t index) { return static_cast<PlannerKind>(index); }
constexpr std::size_t IndexOf(PlannerKind kind) { return static_cast<std::size_t>(kind); }

constexpr const PlannerTraits& TraitsOf(PlannerKind kind) {
  return IndexOf(kind) < kPlanners.size() ? kPlanners[IndexOf(kind)] : kPlanners[0];
}
constexpr bool Offers(PlannerKind kind, PlannerUse use) { return Offers(TraitsOf(kind), use); }

// Calls f.template operator()<Descriptor>() for the descriptor at `index` of `List` and returns
// its result (a value-initialised one for an index past the end). Every call must return the
// same type.
template <class... Planners, class F>
auto VisitPlanner(PlannerList<Planners...>, std::size_t index, F&& f) {
  using Result =
      decltype(f.template operator()<std::tuple_element_t<0, std::tuple<Planners...>>>());
  Result result{};
  std::size_t i = 0;
  (void)((i++ == index ? (result = f.template operator()<Planners>(), true) : false) || ...);
  return result;
}
template <class F>
auto VisitPlanner(PlannerKind kind, F&& f) {
  return VisitPlanner(RegisteredPlanners{}, IndexOf(kind), std::forward<F>(f));
}

// Calls f.template operator()<Descriptor>() for each descriptor of `List`, in order.
template <class... Planners, class F>
void ForEachPlanner(PlannerList<Planners...>, F&& f) {
  (f.template operator()<Planners>(), ...);
}

// The names a use accepts, comma-separated, in kPlanners order (kMission: the one-shot planners
// first, then the others).
std::string PlannerNames(PlannerUse use);
// Parses a planner name for `use`; on failure writes
// "unknown <what> 'text' (valid: <PlannerNames(use)>)" into *error (when not null).
bool PlannerFromString(std::string_view text, PlannerUse use, PlannerKind* kind, std::string* error,
                       std::string_view what = "planner");

namespace internal {
constexpr bool NamesAreUnique() {
  for (std::size_t i = 0; i < kPlanners.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (kPlanners[i].name == kPlanners[j].name) return false;
    }
  }
  return true;
}
static_assert(NamesAreUnique(), "each planner in RISKPLAN_PLANNERS has a name of its own");
}  // namespace internal

}  // namespace riskplan

template <>
struct riskplan::EnumNames<riskplan::PlannerKind> {
  static constexpr auto kNames = [] {
    std::array<std::pair<PlannerKind, std::string_view>, kPlanners.size()> names{};
    for (std::size_t i = 0; i < kPlanners.size(); ++i) names[i] = {KindAt(i), kPlanners[i].name};
    return names;
  }();
};
