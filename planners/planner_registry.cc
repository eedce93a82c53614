#include "riskplan/planners/planner_registry.h"

namespace riskplan {

std::string PlannerNames(PlannerUse use) {
  std::string out;
  auto add = [&](const PlannerTraits& t) {
    if (!out.empty()) out += ", ";
    out += t.name;
  };
  if (use == PlannerUse::kMission) {
    for (const PlannerTraits& t : kPlanners)
      if (t.one_shot) add(t);
    for (const PlannerTraits& t : kPlanners)
      if (!t.one_shot && t.replanning) add(t);
    return out;
  }
  for (const PlannerTraits& t : kPlanners)
    if (Offers(t, use)) add(t);
  return out;
}

bool PlannerFromString(std::string_view text, PlannerUse use, PlannerKind* kind, std::string* error,
                       std::string_view what) {
  for (std::size_t i = 0; i < kPlanners.size(); ++i) {
    if (kPlanners[i].name == text && Offers(kPlanners[i], use)) {
      *kind = KindAt(i);
      return true;
    }
  }
  if (error != nullptr) {
    *error = "unknown " + std::string(what) + " '" + std::string(text) +
             "' (valid: " + PlannerNames(use) + ")";
  }
  return false;
}

}  // namespace riskplan
