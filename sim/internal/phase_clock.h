// The mission loop's CPU time split (MissionSummary::time_split) at a cost the loop does not feel.
//
// Reading the thread's CPU clock (CLOCK_THREAD_CPUTIME_ID) is a system call: about 1.4 us on this
// project's virtual machines, against about 30 ns for the monotonic clock, which the vDSO answers
// in user space. Timing the control, physics and logging of every physics step with the CPU clock
// took 8 such reads per step, 2.1 M reads in a 25-goal mission: a quarter of the mission's CPU.
//
// So the phases are timed with the monotonic clock, and the thread's CPU clock is read only when
// Settle() is called (the mission calls it once per depth frame, every 24 physics steps by
// default). The CPU time spent since the previous Settle() is shared out among the phases in
// proportion to the wall time each took in that interval; the interval's untimed rest (the loop's
// own bookkeeping) keeps its share and belongs to no phase. On an otherwise idle core wall and CPU
// time agree and the shares are the phases' CPU times; when the thread is preempted, the lost
// time is taken out of the phases that were running in proportion to their duration, which is
// what a preemption at a uniformly random moment would do on average.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>

#include "riskplan/core/cpu_clock.h"

namespace riskplan::sim::internal {

// `WallClock` is a std::chrono clock; `CpuSeconds` a callable returning the thread's CPU time in
// seconds (both replaceable so that the sharing can be tested with fake clocks).
template <int kPhases, typename WallClock = std::chrono::steady_clock,
          typename CpuSeconds = double (*)()>
class PhaseClock {
 public:
  explicit PhaseClock(CpuSeconds cpu_seconds = &ThreadCpuSeconds)
      : cpu_seconds_(cpu_seconds), last_cpu_(cpu_seconds_()), last_wall_(WallClock::now()) {}

  // Adds the wall time of its lifetime to `phase` of the current interval.
  class Scope {
   public:
    Scope(PhaseClock* clock, int phase) : clock_(clock), phase_(phase), start_(WallClock::now()) {}
    ~Scope() { clock_->wall_[phase_] += WallClock::now() - start_; }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseClock* clock_;
    int phase_;
    typename WallClock::time_point start_;
  };

  // Ends the current interval: reads the CPU clock once and adds each phase's share of the CPU time
  // spent since the previous call (or the construction) to its total. Not within a Scope.
  void Settle() {
    const double cpu = cpu_seconds_();
    const typename WallClock::time_point wall = WallClock::now();
    const double spent_cpu = cpu - last_cpu_;
    const double spent_wall = std::chrono::duration<double>(wall - last_wall_).count();
    for (int p = 0; p < kPhases; ++p) {
      const double w = std::chrono::duration<double>(wall_[p]).count();
      // A phase never gets more than the interval's CPU (the two clocks' granularity).
      const double share = spent_wall > 0.0 ? w / spent_wall : 0.0;
      totals_[p] += spent_cpu * (share < 1.0 ? share : 1.0);
      wall_[p] = {};
    }
    last_cpu_ = cpu;
    last_wall_ = wall;
  }

  // The CPU seconds given to `phase` up to the last Settle().
  double seconds(int phase) const { return totals_[phase]; }

 private:
  CpuSeconds cpu_seconds_;
  double last_cpu_;
  typename WallClock::time_point last_wall_;
  std::array<typename WallClock::duration, kPhases> wall_{};
  std::array<double, kPhases> totals_{};
};

}  // namespace riskplan::sim::internal
