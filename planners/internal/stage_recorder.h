// One stage of an anytime search (ARA*, Anytime D*: one weight of the schedule) as a row of
// SearchSummary::stages (planners-internal). Constructed when the stage begins, it keeps the
// Summary's expansion count and a stop watch; Record adds the stage's row when it ends.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan::internal {

class StageRecorder {
 public:
  // `graph`: the graph's kName; `weight`: the stage's heuristic weight alpha.
  StageRecorder(std::string_view graph, double weight, const SearchSummary& s)
      : graph_(graph), weight_(weight), expansions_before_(s.expansions) {}

  // Appends the stage's row to s->stages. `completed`: the stage ran to its end (else the stop
  // condition interrupted it and s->status says why); `cost`: the best goal cost it reached
  // (infinity: none, recorded as kNoPath).
  void Record(bool completed, double cost, SearchSummary* s) const {
    StageSummary st;
    st.graph = graph_;
    st.heuristic_weight = weight_;
    st.expansions = s->expansions - expansions_before_;
    st.time_in_seconds = watch_.Seconds();
    st.cost = cost;
    st.status = !completed         ? s->status
                : std::isinf(cost) ? SearchStatus::kNoPath
                                   : SearchStatus::kSolved;
    s->stages.push_back(st);
  }

 private:
  StopWatch watch_;
  std::string_view graph_;
  double weight_;
  std::int64_t expansions_before_;
};

}  // namespace riskplan::internal
