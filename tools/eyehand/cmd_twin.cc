// eyehand twin --rig RIG --out DIR: the simulated rig served through the real device
// protocols (tools/twin/digital_twin.h) until interrupted (Ctrl-C, SIGTERM). Point any
// command at DIR/twin.yaml to run it through the PTU, Dynamixel and camera backends.
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"

#include "tools/twin/digital_twin.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <pthread.h>
#include <thread>
#include <unistd.h>

namespace eyehand::cli {
namespace {

struct TwinCommandOptions {
  twin::TwinOptions twin;
  std::string transport = "mjpeg";
  int seconds = 0;  // 0: until interrupted
  bool no_calibrate = false;
};

int run_twin(TwinCommandOptions o) {
  // Block the stop signals before any thread starts; one thread waits for them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  static std::atomic<bool> stop{false};
  std::thread([stop_signals] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    stop = true;
  }).detach();

  o.twin.stream.format = twin::stream_format_from_name(o.transport);
  o.twin.calibrate = !o.no_calibrate;
  const bool tty = isatty(2);
  if (tty) std::fprintf(stderr, "twin: starting (devices, camera stream, self-calibration)...\n");
  twin::DigitalTwin t(o.twin);
  std::cout << t.rig_file().string() << std::endl;  // ready: the rig file is in place
  if (tty) {
    std::fprintf(stderr, "twin: serving; run e.g. eyehand train --rig %s --out DIR; Ctrl-C to stop\n", t.rig_file().c_str());
  }
  const auto started = std::chrono::steady_clock::now();
  t.run(stop, [&](const twin::TwinStats& s) {
    if (tty) {
      std::fprintf(stderr, "\rtwin: %llu ticks (%llu late), step %.1f ms median, frames sent %llu, readers %llu   ",
                   static_cast<unsigned long long>(s.ticks), static_cast<unsigned long long>(s.late_ticks), s.step_ms_median,
                   static_cast<unsigned long long>(s.stream.sent), static_cast<unsigned long long>(s.stream.connections));
    }
    if (o.seconds > 0 && std::chrono::steady_clock::now() - started >= std::chrono::seconds(o.seconds)) stop = true;
  });
  const twin::TwinStats s = t.stats();
  std::fprintf(stderr, "%stwin: stopped after %llu ticks (%llu late; step median %.2f ms, 99th percentile %.2f ms); "
               "frames published %llu, sent %llu, replaced before sending %llu; %llu readers\n", tty ? "\n" : "",
               static_cast<unsigned long long>(s.ticks), static_cast<unsigned long long>(s.late_ticks), s.step_ms_median,
               s.step_ms_p99, static_cast<unsigned long long>(s.stream.published), static_cast<unsigned long long>(s.stream.sent),
               static_cast<unsigned long long>(s.stream.replaced), static_cast<unsigned long long>(s.stream.connections));
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND(
    "twin", "Serve a simulated rig through the real device protocols (PTU, Dynamixel, camera stream); "
            "writes OUT/twin.yaml for other commands' --rig",
    [](CLI::App& app) -> std::function<int()> {
      auto o = std::make_shared<TwinCommandOptions>();
      o->twin.rig = default_rig_path();
      app.add_option("--rig", o->twin.rig, "the simulated rig to serve")->capture_default_str();
      app.add_option("--out", o->twin.out, "folder for twin.yaml, the device links, the stream and the calibration")
          ->required();
      add_force_flag(app, o->twin.force);
      app.add_option("--transport", o->transport, "camera stream: mjpeg (lossy, no added latency) or bmp (lossless, "
                                                  "about a frame of added latency)")
          ->capture_default_str()->check(CLI::IsMember({"mjpeg", "bmp"}));
      app.add_option("--jpeg-quality", o->twin.stream.jpeg_quality, "JPEG quality of the mjpeg transport")
          ->capture_default_str()->check(CLI::Range(1, 100));
      app.add_option("--ptu-baud", o->twin.ptu_baud, "the PTU line's baud rate")->capture_default_str();
      // A flag of its own: a negated flag ("!--no-calibrate") shows a raw "{false}" in --help.
      app.add_flag("--no-calibrate", o->no_calibrate, "write the exact camera instead of calibrating from rendered chessboards");
      app.add_option("--seconds", o->seconds, "stop after this long (default: until interrupted)")->check(eyehand::cli::integer_in(1, 1'000'000));
      return [o] { return run_twin(*o); };
    });

}  // namespace eyehand::cli
