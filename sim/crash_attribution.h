// Why a flight crashed: every crash falls in one class, decided from the flight's record and the
// ground truth, in this order:
//   planner        (d) the path being flown entered, when it was planned, a cell above the risk
//                      ceiling or known to be an obstacle: the planner broke its own rule;
//   follower       (c) the vehicle was farther than the corridor tolerance from the planned path
//                      (or from the point it held; while it turns onto a new path, from the
//                      nearer of the new and the replaced one): the follower left the planned
//                      cells;
//   unobserved     (a) no planning cell the solid occupies within reach of the hull was an
//                      obstacle in the map before the crash: the planner could not have known;
//   accepted-risk  (b) the obstacle was observed and the path was legal: a risk the planner took.
// (c) and (d) are defects of the framework; (a) and (b) are what the risk model is about.
// The corridor tolerance defaults to the clearance a planning cell leaves around the hull,
// cell / 2 - body radius (0.2 m for 1 m cells and the Iris's 0.3 m).
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "riskplan/core/enum_names.h"

namespace riskplan::sim {

enum class CrashClass { kNone, kPlanner, kFollower, kUnobserved, kAcceptedRisk };

struct CrashFacts {
  bool path_legal = true;  // every cell of the flown path, after the start, when planned
  double cross_track_in_meters = 0.0;
  double corridor_tolerance_in_meters = 0.2;
  bool obstacle_observed = false;
};

CrashClass AttributeCrash(const CrashFacts& facts);
inline bool IsDefect(CrashClass c) {
  return c == CrashClass::kPlanner || c == CrashClass::kFollower;
}

}  // namespace riskplan::sim

namespace riskplan {
template <>
struct EnumNames<sim::CrashClass> {
  static constexpr std::array<std::pair<sim::CrashClass, std::string_view>, 5> kNames{
      {{sim::CrashClass::kNone, "none"},
       {sim::CrashClass::kPlanner, "planner"},
       {sim::CrashClass::kFollower, "follower"},
       {sim::CrashClass::kUnobserved, "unobserved"},
       {sim::CrashClass::kAcceptedRisk, "accepted-risk"}}};
};
}  // namespace riskplan
