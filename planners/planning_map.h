// The small interface every planning map offers the graphs: a grid geometry and, per cell, a risk
// (planners/risk_model.h) and whether it was ever observed. DenseRiskMap implements it over a
// dense voxel array; maps/ implements it over an OctoMap. Graphs are templated on it, so no search
// algorithm knows which map it runs on.
#pragma once

#include <concepts>

#include "riskplan/core/types.h"

namespace riskplan {

template <class M>
concept PlanningMap = requires(const M& m, CellId c, int z) {
  { m.geometry() } -> std::convertible_to<const GridGeometry&>;
  // Risk of entering cell c (occupancy, neighbourhood and height-prior terms). Called in the
  // search's inner loop: must be cheap.
  { m.Risk(c) } -> std::convertible_to<double>;
  { m.IsKnown(c) } -> std::convertible_to<bool>;
  // p_prior at the centre altitude of layer z, for the risk heuristic (eq. 5.8).
  { m.PriorRisk(z) } -> std::convertible_to<double>;
};

}  // namespace riskplan
