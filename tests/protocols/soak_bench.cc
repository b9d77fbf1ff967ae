// Soak: step + render + vision on the default simulated rig for a long stretch of
// simulated time (default one hour, 90,000 ticks), the head following the hand as the
// arm sweeps. Samples resident memory and open file descriptors every simulated
// minute and prints the growth after a warm-up minute. Not a ctest: it runs for tens of
// minutes. Usage: bench_soak [SIMULATED_SECONDS]
#include "rig/load.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/protocols/tracking.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

double resident_mb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

long open_fds() {
  long n = 0;
  for (auto it = std::filesystem::directory_iterator("/proc/self/fd"); it != std::filesystem::directory_iterator(); ++it) ++n;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace eyehand;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 3600.0;
  if (!(seconds >= 120.0)) {
    std::fprintf(stderr, "bench_soak: SIMULATED_SECONDS must be >= 120 (a warm-up minute and one more), got '%s'\n",
                 argc > 1 ? argv[1] : "");
    return 2;
  }
  auto rig = rig::open_rig(std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml");
  rig->activate();
  protocols::HandEyeLoop loop(*rig, protocols::experiment_hand_eye_config());
  loop.follow(vision::Led::kRed);
  const double tick = rig->tick_seconds();
  const long ticks = std::lround(seconds / tick), per_minute = std::lround(60.0 / tick);
  const Eigen::Vector2d centre(-5 * M_PI / 180, 70 * M_PI / 180), amplitude(30 * M_PI / 180, 20 * M_PI / 180);
  double warm_rss = 0, peak_rss = 0;
  long warm_fds = 0, max_fds = 0, seen = 0;
  const auto start = std::chrono::steady_clock::now();
  std::printf("%10s %12s %8s %10s\n", "sim_min", "rss_MB", "fds", "seen_%");
  for (long t = 1; t <= ticks; ++t) {
    const double s = static_cast<double>(t) * tick;
    loop.command_arm(centre + Eigen::Vector2d(amplitude[0] * std::sin(2 * M_PI * s / 37.0),
                                              amplitude[1] * std::sin(2 * M_PI * s / 23.0)));
    const protocols::TickView view = loop.tick();
    seen += view.red_point.valid();
    if (t % per_minute == 0) {
      const double rss = resident_mb();
      const long fds = open_fds();
      if (t == per_minute) warm_rss = rss, warm_fds = fds;
      peak_rss = std::max(peak_rss, rss);
      max_fds = std::max(max_fds, fds);
      std::printf("%10.0f %12.2f %8ld %10.1f\n", s / 60.0, rss, fds, 100.0 * seen / static_cast<double>(t));
      std::fflush(stdout);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("soak: %.0f s simulated in %.0f s; resident %.2f MB after the warm-up minute, %.2f MB at the end "
              "(growth %.2f MB, peak %.2f MB); open fds %ld after warm-up, at most %ld\n",
              seconds, wall, warm_rss, resident_mb(), resident_mb() - warm_rss, peak_rss, warm_fds, max_fds);
  return 0;
}
