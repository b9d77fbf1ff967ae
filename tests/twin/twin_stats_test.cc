// The twin's statistics while it ticks: reported about once a second from a thread of
// their own, never from the tick's, and counting every tick of the run.
#include "tools/twin/digital_twin.h"

#include "tests/temp_dir.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

namespace eyehand::twin {
namespace {
using eyehand::testing::TempDir;

TEST(TwinStats, AreReportedFromAThreadOfTheirOwnWhileTheTwinTicks) {
  TempDir tmp("twin_stats");
  TwinOptions options;
  options.rig = std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml";
  options.out = tmp.path() / "twin";
  options.calibrate = false;
  // Built, run and destroyed on this thread: the renderer's GL context is this thread's.
  DigitalTwin twin(options);
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::vector<std::thread::id> reporters;
  std::vector<TwinStats> reports;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    stop = true;
  });
  twin.run(stop, [&](const TwinStats& s) {
    std::lock_guard lock(mutex);
    reporters.push_back(std::this_thread::get_id());
    reports.push_back(s);
  });
  stopper.join();
  ASSERT_GE(reports.size(), 1u);
  for (const std::thread::id id : reporters) EXPECT_NE(id, std::this_thread::get_id()) << "reported on the tick's thread";
  const TwinStats end = twin.stats();
  EXPECT_GT(reports.front().ticks, 0u);
  EXPECT_GE(end.ticks, reports.back().ticks);
  EXPECT_GT(end.step_ms_median, 0);
  EXPECT_GE(end.step_ms_p99, end.step_ms_median);
}

}  // namespace
}  // namespace eyehand::twin
