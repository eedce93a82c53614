// sim/internal/phase_clock.h: each interval's CPU time is shared out among the phases in
// proportion to their wall time, checked against the formula with fake clocks that the test
// advances by hand; and, with the real clocks, the shares never add up to more than the CPU time.
#include "riskplan/sim/internal/phase_clock.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace riskplan::sim::internal {
namespace {

// A hand-driven wall clock and CPU clock.
struct FakeWall {
  using rep = std::int64_t;
  using period = std::nano;
  using duration = std::chrono::nanoseconds;
  using time_point = std::chrono::time_point<FakeWall>;
  static constexpr bool is_steady = true;
  static inline std::int64_t now_ns = 0;
  static time_point now() { return time_point(duration(now_ns)); }
};
double fake_cpu = 0.0;
double FakeCpu() { return fake_cpu; }

using Clock3 = PhaseClock<3, FakeWall, double (*)()>;

// Spends `wall_ns` of wall time, `cpu` seconds of it on the CPU.
void Spend(std::int64_t wall_ns, double cpu) {
  FakeWall::now_ns += wall_ns;
  fake_cpu += cpu;
}

TEST(PhaseClock, SharesEachIntervalsCpuTimeInProportionToWallTime) {
  FakeWall::now_ns = 1000;
  fake_cpu = 5.0;
  Clock3 clock(&FakeCpu);
  // Interval 1: phase 0 runs 3 ms, phase 1 runs 1 ms, 1 ms untimed; the thread got 2.5 ms of CPU
  // (it was preempted for half the interval).
  {
    Clock3::Scope s(&clock, 0);
    Spend(3'000'000, 0.0015);
  }
  {
    Clock3::Scope s(&clock, 1);
    Spend(1'000'000, 0.0005);
  }
  Spend(1'000'000, 0.0005);
  clock.Settle();
  EXPECT_NEAR(clock.seconds(0), 0.0025 * 3.0 / 5.0, 1e-15);
  EXPECT_NEAR(clock.seconds(1), 0.0025 * 1.0 / 5.0, 1e-15);
  EXPECT_EQ(clock.seconds(2), 0.0);

  // Interval 2: only phase 2, twice, all of the interval on the CPU; the earlier totals stay.
  for (int i = 0; i < 2; ++i) {
    Clock3::Scope s(&clock, 2);
    Spend(2'000'000, 0.002);
  }
  clock.Settle();
  EXPECT_NEAR(clock.seconds(0), 0.0015, 1e-15);
  EXPECT_NEAR(clock.seconds(1), 0.0005, 1e-15);
  EXPECT_NEAR(clock.seconds(2), 0.004, 1e-15);

  // An interval with no timed phase adds nothing; a phase that filled its interval gets all of the
  // interval's CPU, even when the CPU clock ran ahead of the wall clock (their granularities).
  Spend(1'000'000, 0.001);
  clock.Settle();
  {
    Clock3::Scope s(&clock, 0);
    Spend(1'000'000, 0.003);
  }
  clock.Settle();
  EXPECT_NEAR(clock.seconds(0), 0.0015 + 0.003, 1e-15);
  EXPECT_NEAR(clock.seconds(2), 0.004, 1e-15);
}

TEST(PhaseClock, RealClocksNeverShareOutMoreThanTheThreadsCpuTime) {
  const double cpu_start = ThreadCpuSeconds();
  PhaseClock<2> clock;
  volatile double sink = 0.0;
  for (int frame = 0; frame < 20; ++frame) {
    {
      PhaseClock<2>::Scope s(&clock, frame % 2);
      for (int i = 0; i < 20000; ++i) sink = sink + std::sqrt(static_cast<double>(i));
    }
    clock.Settle();
  }
  const double cpu = ThreadCpuSeconds() - cpu_start;
  EXPECT_GT(clock.seconds(0), 0.0);
  EXPECT_GT(clock.seconds(1), 0.0);
  EXPECT_LE(clock.seconds(0) + clock.seconds(1), cpu);
}

}  // namespace
}  // namespace riskplan::sim::internal
