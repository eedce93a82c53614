#include "riskplan/sim/crash_attribution.h"

namespace riskplan::sim {

CrashClass AttributeCrash(const CrashFacts& f) {
  if (!f.path_legal) return CrashClass::kPlanner;
  if (f.cross_track_in_meters > f.corridor_tolerance_in_meters) return CrashClass::kFollower;
  if (!f.obstacle_observed) return CrashClass::kUnobserved;
  return CrashClass::kAcceptedRisk;
}

}  // namespace riskplan::sim
