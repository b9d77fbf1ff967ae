// Soak: step + render + vision on the default simulated rig for a long stretch of
// simulated time (default one hour, 90,000 ticks), the head following the hand as the
// arm sweeps. Every 10 simulated seconds it samples resident memory, open file
// descriptors, the OpenGL objects alive in the rendering context and the EGL contexts and
// displays alive in the process; it writes them to
// OUT/soak.csv and draws OUT/soak.png, and exits 1 when, after the warm-up minute,
// resident memory grew by 1 MB or more or any handle count grew. Not a ctest: it runs
// for tens of minutes.
// Usage: bench_soak [--seconds S] [--out DIR]   (S >= 120, default 3600; DIR default soak)
#include "model/core/atomic_file.h"
#include "rig/load.h"
#include "sim/render/render_info.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/protocols/plot.h"
#include "tools/protocols/tracking.h"

#include <EGL/egl.h>
#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

// EGL has no call that lists a display's contexts, so this program counts them itself: it
// defines the EGL entry points that create and destroy contexts and displays, and the
// dynamic linker binds the renderer's calls to these (an executable's symbols come first;
// the target exports them, tests/protocols/CMakeLists.txt). Each forwards to libEGL's own
// (RTLD_NEXT) and records what is alive. The count is independent of the renderer's code:
// a context it forgets to destroy, or a display it initialises again, shows here.
namespace {
namespace egl_live {
std::mutex mutex;
std::set<EGLContext> contexts;
std::set<EGLDisplay> displays;

template <typename F>
F next(const char* name) {
  void* f = dlsym(RTLD_NEXT, name);
  if (f == nullptr) {
    std::fprintf(stderr, "bench_soak: libEGL has no %s (%s)\n", name, dlerror());
    std::abort();
  }
  return reinterpret_cast<F>(f);
}

long count() {
  std::lock_guard lock(mutex);
  return static_cast<long>(contexts.size() + displays.size());
}
}  // namespace egl_live
}  // namespace

extern "C" {
EGLContext eglCreateContext(EGLDisplay dpy, EGLConfig config, EGLContext share, const EGLint* attribs) {
  static const auto real = egl_live::next<decltype(&eglCreateContext)>("eglCreateContext");
  const EGLContext c = real(dpy, config, share, attribs);
  std::lock_guard lock(egl_live::mutex);
  if (c != EGL_NO_CONTEXT) egl_live::contexts.insert(c);
  return c;
}
EGLBoolean eglDestroyContext(EGLDisplay dpy, EGLContext ctx) {
  static const auto real = egl_live::next<decltype(&eglDestroyContext)>("eglDestroyContext");
  const EGLBoolean ok = real(dpy, ctx);
  std::lock_guard lock(egl_live::mutex);
  if (ok) egl_live::contexts.erase(ctx);
  return ok;
}
EGLBoolean eglInitialize(EGLDisplay dpy, EGLint* major, EGLint* minor) {
  static const auto real = egl_live::next<decltype(&eglInitialize)>("eglInitialize");
  const EGLBoolean ok = real(dpy, major, minor);
  std::lock_guard lock(egl_live::mutex);
  if (ok) egl_live::displays.insert(dpy);
  return ok;
}
EGLBoolean eglTerminate(EGLDisplay dpy) {
  static const auto real = egl_live::next<decltype(&eglTerminate)>("eglTerminate");
  const EGLBoolean ok = real(dpy);
  std::lock_guard lock(egl_live::mutex);
  if (ok) egl_live::displays.erase(dpy);
  return ok;
}
}  // extern "C"

namespace {

namespace fs = std::filesystem;
using namespace eyehand;

constexpr double kSampleEvery_s = 10.0, kWarmup_s = 60.0, kAllowedGrowth_mb = 1.0;

double resident_mb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

long open_fds() {
  long n = 0;
  for (auto it = fs::directory_iterator("/proc/self/fd"); it != fs::directory_iterator(); ++it) ++n;
  return n - 1;  // the iterator's own descriptor
}

struct Sample {
  double sim_s, wall_s, rss_mb;
  long fds, gl_objects, egl_objects;
  double seen;  // fraction of ticks so far with the red LED seen in both eyes
};

struct Args {
  double seconds = 3600.0;
  fs::path out = "soak";
};

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr, "bench_soak: %s\nusage: bench_soak [--seconds S] [--out DIR]   (S in [120, 1e6], default 3600)\n",
               problem.c_str());
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) usage(flag + ": expected a value");
    const std::string value = argv[++i];
    if (flag == "--seconds") {
      const char* end = value.data() + value.size();
      const auto [p, ec] = std::from_chars(value.data(), end, a.seconds);
      if (ec != std::errc() || p != end || !(a.seconds >= 120.0 && a.seconds <= 1e6))
        usage("--seconds: expected seconds in [120, 1e6] (a warm-up minute and one more), got '" + value + "'");
    } else if (flag == "--out") {
      a.out = value;
    } else {
      usage("unknown option '" + flag + "'");
    }
  }
  return a;
}

void write_csv(const fs::path& file, const std::vector<Sample>& samples) {
  std::ostringstream o;
  o << "sim_s,wall_s,rss_mb,fds,gl_objects,egl_objects,seen_fraction\n";
  for (const auto& s : samples)
    o << s.sim_s << ',' << s.wall_s << ',' << s.rss_mb << ',' << s.fds << ',' << s.gl_objects << ',' << s.egl_objects << ',' << s.seen << '\n';
  eyehand::write_file_atomic(file, o.str());
}

void draw(const fs::path& png, const std::vector<Sample>& samples, double warm_rss) {
  protocols::Series rss{"resident memory", {}, {}, "lines", "#1f77b4"}, limit{"after warm-up + 1 MB", {}, {}, "lines", "#d62728"};
  protocols::Series fds{"open file descriptors", {}, {}, "lines", "#2ca02c"}, gl{"live OpenGL objects", {}, {}, "lines", "#9467bd"};
  protocols::Series egl{"live EGL contexts and displays", {}, {}, "lines", "#ff7f0e"};
  for (const auto& s : samples) {
    const double minute = s.sim_s / 60.0;
    rss.x.push_back(minute), rss.y.push_back(s.rss_mb);
    fds.x.push_back(minute), fds.y.push_back(static_cast<double>(s.fds));
    gl.x.push_back(minute), gl.y.push_back(static_cast<double>(s.gl_objects));
    egl.x.push_back(minute), egl.y.push_back(static_cast<double>(s.egl_objects));
    if (s.sim_s >= kWarmup_s) limit.x.push_back(minute), limit.y.push_back(warm_rss + kAllowedGrowth_mb);
  }
  protocols::Figure f;
  f.title = "Soak: step + render + vision on assets/rigs/sim.yaml";
  f.width_px = 900, f.height_px = 700;
  protocols::Panel memory{"Resident memory", "simulated time (min)", "RSS (MB)", {rss, limit}};
  protocols::Panel handles{"Handles", "simulated time (min)", "count", {fds, gl, egl}};
  // Constant counts would sit on the edge of an automatic range, hidden: from zero up.
  const double most = std::max(*std::max_element(fds.y.begin(), fds.y.end()), *std::max_element(gl.y.begin(), gl.y.end()));
  handles.ymin = 0, handles.ymax = 1.25 * most + 1;
  f.panels = {memory, handles};
  protocols::save_png(f, png);
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  fs::create_directories(args.out);
  auto rig = rig::open_rig(std::string(EYEHAND_ASSETS_DIR) + "/rigs/sim.yaml");
  rig->activate();
  protocols::HandEyeLoop loop(*rig, protocols::experiment_hand_eye_config());
  loop.follow(vision::Led::kRed);
  const double tick = rig->tick_seconds();
  const long ticks = std::lround(args.seconds / tick), per_sample = std::lround(kSampleEvery_s / tick);
  const Eigen::Vector2d centre(-5 * M_PI / 180, 70 * M_PI / 180), amplitude(30 * M_PI / 180, 20 * M_PI / 180);
  std::vector<Sample> samples;
  samples.reserve(static_cast<std::size_t>(ticks / per_sample) + 1);  // no growth of ours in the samples
  std::size_t warm_index = 0;  // the first sample after the warm-up minute
  long seen = 0;
  const auto start = std::chrono::steady_clock::now();
  std::printf("%10s %12s %8s %10s %10s %10s\n", "sim_min", "rss_MB", "fds", "gl_objs", "egl_objs", "seen_%");
  for (long t = 1; t <= ticks; ++t) {
    const double s = static_cast<double>(t) * tick;
    loop.command_arm(centre + Eigen::Vector2d(amplitude[0] * std::sin(2 * M_PI * s / 37.0),
                                              amplitude[1] * std::sin(2 * M_PI * s / 23.0)));
    const protocols::TickView view = loop.tick();
    seen += view.red_point.valid();
    if (t % per_sample != 0) continue;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    samples.push_back({s, wall, resident_mb(), open_fds(), render::live_gl_objects().total(),
                       egl_live::count(), static_cast<double>(seen) / static_cast<double>(t)});
    if (s < kWarmup_s) warm_index = samples.size();
    if (t % (6 * per_sample) == 0) {
      const Sample& x = samples.back();
      std::printf("%10.0f %12.2f %8ld %10ld %10ld %10.1f\n", s / 60.0, x.rss_mb, x.fds, x.gl_objects, x.egl_objects,
                  100.0 * x.seen);
      std::fflush(stdout);
    }
  }
  const Sample& last = samples.back();
  const Sample* warm = &samples[warm_index];
  if (warm->egl_objects == 0) {
    // The renderer made a context, so the count cannot be zero unless the calls bypassed it.
    std::printf("soak: FAILED: no EGL context or display seen: the renderer's EGL calls did not reach this "
                "program's counting entry points\n");
    return 1;
  }
  double peak = 0;
  long max_fds = 0, max_gl = 0, max_egl = 0;
  for (const auto& x : samples) {
    if (x.sim_s < warm->sim_s) continue;
    peak = std::max(peak, x.rss_mb), max_fds = std::max(max_fds, x.fds);
    max_gl = std::max(max_gl, x.gl_objects), max_egl = std::max(max_egl, x.egl_objects);
  }
  write_csv(args.out / "soak.csv", samples);
  draw(args.out / "soak.png", samples, warm->rss_mb);
  const double growth = last.rss_mb - warm->rss_mb;
  std::printf("soak: %.0f s simulated in %.0f s; after the warm-up minute resident %.2f MB, at the end %.2f MB "
              "(growth %.2f MB, peak %.2f MB); open fds %ld after warm-up, at most %ld; OpenGL objects %ld after "
              "warm-up, at most %ld; EGL contexts and displays %ld after warm-up, at most %ld; %s and %s\n",
              args.seconds, last.wall_s, warm->rss_mb, last.rss_mb, growth, peak, warm->fds, max_fds, warm->gl_objects,
              max_gl, warm->egl_objects, max_egl, (args.out / "soak.csv").c_str(), (args.out / "soak.png").c_str());
  const bool ok = growth < kAllowedGrowth_mb && max_fds <= warm->fds && max_gl <= warm->gl_objects &&
                  max_egl <= warm->egl_objects;
  if (!ok) std::printf("soak: FAILED: memory grew by %.2f MB (limit %.0f) or a handle count grew\n", growth, kAllowedGrowth_mb);
  return ok ? 0 : 1;
}
