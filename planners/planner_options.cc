#include <sstream>

#include "riskplan/planners/planner.h"

namespace riskplan {

bool PlannerOptions::IsValid(std::string* error) const {
  if (!Offers(planner, PlannerUse::kOneShot)) {
    if (error) {
      *error = "planner = " + std::string(TraitsOf(planner).name) +
               " is not a one-shot planner (valid: " + PlannerNames(PlannerUse::kOneShot) + ")";
    }
    return false;
  }
  if (!cost.IsValid(error) || !search.IsValid(error)) return false;
  if (planner == PlannerKind::kStaged && !pipeline.IsValid(error)) return false;
  if (planner == PlannerKind::kSafest && cost.objective != Objective::kExpectedRisk &&
      cost.objective != Objective::kSafest) {
    if (error) *error = "planner 'safest' sets the objective itself; leave cost.objective alone";
    return false;
  }
  if (layer < 0) {
    if (error) *error = "layer = " + std::to_string(layer) + " must be >= 0";
    return false;
  }
  return true;
}

}  // namespace riskplan
