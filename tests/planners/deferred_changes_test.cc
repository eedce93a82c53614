// The waiting changed cells of the incremental searches (planners/internal/deferred_changes.h),
// against a plain map from cell to bound under random deferrals, cancellations, takes and
// re-bounds.
#include "riskplan/planners/internal/deferred_changes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <vector>

namespace riskplan::internal {
namespace {

constexpr CellId kCells = 40;

// Few distinct values, so bounds tie with each other and with the limits.
double Draw(std::mt19937_64& rng) { return static_cast<double>(rng() % 10) * 0.5; }

void ExpectSame(const DeferredChanges& d, const std::map<CellId, double>& mirror, int step) {
  ASSERT_EQ(d.Waiting(), mirror.size()) << "step " << step;
  for (CellId c = 0; c < kCells; ++c) {
    const auto it = mirror.find(c);
    const double want = it == mirror.end() ? DeferredChanges::kInf : it->second;
    ASSERT_EQ(d.BoundOf(c), want) << "step " << step << " cell " << c;
    ASSERT_EQ(d.IsWaiting(c), it != mirror.end()) << "step " << step << " cell " << c;
  }
  std::vector<CellId> listed;
  d.ForEachWaiting([&](CellId c) { listed.push_back(c); });
  std::sort(listed.begin(), listed.end());
  listed.erase(std::unique(listed.begin(), listed.end()), listed.end());
  ASSERT_EQ(listed.size(), mirror.size()) << "step " << step;
}

TEST(DeferredChanges, AgreesWithAMapUnderRandomOperations) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    std::mt19937_64 rng(seed);
    DeferredChanges d;
    d.Begin(static_cast<std::size_t>(kCells));
    std::map<CellId, double> mirror;
    for (int step = 0; step < 400; ++step) {
      const CellId c = static_cast<CellId>(rng() % kCells);
      switch (rng() % 6) {
        case 0:
        case 1: {  // defer: the lower bound wins
          const double b = Draw(rng);
          d.Defer(c, b);
          const auto it = mirror.find(c);
          if (it == mirror.end() || b < it->second) mirror[c] = b;
          break;
        }
        case 2:
          d.Cancel(c);
          mirror.erase(c);
          break;
        case 3: {  // take every cell up to a limit, in order of bound
          const double limit = Draw(rng);
          std::vector<CellId> taken;
          d.TakeUpTo(limit, &taken);
          std::vector<CellId> want;
          for (const auto& [cell, b] : mirror) {
            if (b <= limit) want.push_back(cell);
          }
          for (std::size_t i = 1; i < taken.size(); ++i) {  // in order of bound
            ASSERT_LE(mirror.at(taken[i - 1]), mirror.at(taken[i])) << "step " << step;
          }
          for (CellId t : want) mirror.erase(t);
          std::sort(taken.begin(), taken.end());
          ASSERT_EQ(taken, want) << "seed " << seed << " step " << step;
          break;
        }
        case 4: {  // the minimum
          double want = DeferredChanges::kInf;
          for (const auto& [cell, b] : mirror) want = std::min(want, b);
          ASSERT_EQ(d.MinBound(), want) << "seed " << seed << " step " << step;
          break;
        }
        default: {  // new bounds for all; an infinite one releases the cell
          std::map<CellId, double> next;
          std::map<CellId, double> fresh;
          for (const auto& [cell, b] : mirror) {
            const double nb = rng() % 5 == 0 ? DeferredChanges::kInf : Draw(rng);
            fresh[cell] = nb;
            if (nb < DeferredChanges::kInf) next[cell] = nb;
          }
          d.Rebound([&](CellId cell) { return fresh.at(cell); });
          mirror = next;
          break;
        }
      }
      ExpectSame(d, mirror, step);
      if (HasFatalFailure()) return;
    }
  }
}

TEST(DeferredChanges, BeginForgetsEveryWaitingCell) {
  DeferredChanges d;
  d.Begin(8);
  d.Defer(3, 1.0);
  d.Defer(5, 2.0);
  d.Begin(8);
  EXPECT_EQ(d.Waiting(), 0u);
  EXPECT_FALSE(d.IsWaiting(3));
  EXPECT_EQ(d.MinBound(), DeferredChanges::kInf);
  std::vector<CellId> taken;
  d.TakeUpTo(DeferredChanges::kInf, &taken);
  EXPECT_TRUE(taken.empty());
}

}  // namespace
}  // namespace riskplan::internal
