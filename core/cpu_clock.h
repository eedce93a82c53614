// The calling thread's CPU time, for timings that other processes on a shared machine must not
// distort. Reading it is a system call (about 1.4 us on this project's virtual machines, against
// about 30 ns for std::chrono::steady_clock), so time coarse steps with it, not every small one
// (sim/internal/phase_clock.h shares a frame's CPU time out among finer phases instead).
#pragma once

#include <time.h>

namespace riskplan {

inline double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace riskplan
