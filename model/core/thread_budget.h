// How many threads one of the process's pools may start: its share of the machine.
// EYEHAND_THREADS when set (a sweep worker is given the cores shared out over the
// workers), else the hardware threads. A pool that is given an explicit count keeps it.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace eyehand {

inline constexpr const char* kThreadBudgetVariable = "EYEHAND_THREADS";

// At least 1. A value of EYEHAND_THREADS that is not a positive integer is ignored.
inline int thread_budget() {
  if (const char* env = std::getenv(kThreadBudgetVariable)) {
    char* end = nullptr;
    const long n = std::strtol(env, &end, 10);
    if (end != env && *end == '\0' && n > 0 && n <= 4096) return static_cast<int>(n);
  }
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace eyehand
