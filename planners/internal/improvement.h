// When a newly found cost counts as an improvement, for every search that relaxes edges.
//
// On grids, mathematically equal path costs (sums of 1, sqrt 2 and sqrt 3 taken in different
// orders) differ in their last bits. Comparing them exactly makes A* re-open closed vertices on
// that noise although the octile and 26-connected heuristics are consistent, and makes D* Lite's
// backward search lower the lookahead of vertices it has already made consistent: most of the
// expansions of an open map were such re-openings. An improvement therefore counts only when it
// is larger than a relative kImprovementTolerance of the current value.
//
// What it costs: a rejected improvement leaves g within a relative 1e-12 of the best offer, so a
// returned cost is within a factor (1 + 1e-12)^L of the optimum for a path of L edges (1e-8
// relative at L = 10^4), far below the rounding noise between equal sums the comparison exists
// for. The noise itself grows at most like L * 2^-52 relative, so the rule holds it for paths of
// up to ~4,500 edges in the worst case and far longer in practice (the rounding errors cancel).
#pragma once

namespace riskplan::internal {

inline constexpr double kImprovementTolerance = 1e-12;

// True when `candidate` improves on `current` by more than the tolerance. `current` may be
// infinity (every finite candidate improves); costs are non-negative.
inline bool Improves(double candidate, double current) {
  return candidate < current * (1.0 - kImprovementTolerance);
}

}  // namespace riskplan::internal
