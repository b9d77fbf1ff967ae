// eyehand serve: the live viewer. Opens the rig as every command does (a rig file, a bare
// URDF, a recording folder, the twin's twin.yaml), ticks it in real time and serves one
// page on localhost: the robot's 3-D scene moving with the rig, every camera with the LEDs
// and the fixation point drawn over it, plots of the joints, a slider per joint (a
// recording gets a timeline instead). Runs until Ctrl-C; then every connection is closed
// and the rig deactivated, holding where it is.
#include "tools/eyehand/command.h"

#include "rig/load.h"
#include "rig/recording.h"
#include "tools/protocols/hand_eye_loop.h"
#include "tools/serve/rig_driver.h"
#include "tools/serve/viewer_server.h"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace eyehand;

struct ServeArgs {
  std::string rig = cli::default_rig_path();
  int port = 8080;
};

int run_serve(const ServeArgs& a) {
  // Ctrl-C and SIGTERM are waited for below; blocked before any thread starts, so that
  // every thread inherits the mask and none is interrupted by them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  serve::DriverOptions options;
  options.detector = protocols::HandEyeConfig{}.detector;
  std::error_code ec;
  if (fs::is_regular_file(fs::path(a.rig) / "manifest.json", ec)) {
    options.recording_last_tick = rig::RecordingReader(a.rig).last_tick();
  }
  serve::LiveFeed feed;
  serve::RigDriver driver([&a] { return rig::open_rig(a.rig); }, feed, options);
  serve::ServerOptions server_options;
  server_options.port = a.port;
  serve::ViewerServer server(serve::describe_scene(driver.scene()), feed, driver, server_options);
  std::printf("viewer: %s  (rig %s; on a remote machine: ssh -L %d:localhost:%d HOST; Ctrl-C stops)\n",
              server.url().c_str(), driver.scene().rig_name.c_str(), server.port(), server.port());
  std::fflush(stdout);

  int signal = 0;
  sigwait(&stop_signals, &signal);
  server.stop();  // first: no request reaches the rig's loop after this
  driver.stop();
  std::printf("viewer stopped (%s) after %llu ticks\n", signal == SIGINT ? "Ctrl-C" : "SIGTERM",
              static_cast<unsigned long long>(driver.ticks()));
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND("serve", "the live viewer: the rig's 3-D scene, cameras, plots and joint sliders in a browser",
                         [](CLI::App& app) -> std::function<int()> {
                           auto a = std::make_shared<ServeArgs>();
                           app.add_option("--rig", a->rig, "rig description (YAML), URDF or recording folder")
                               ->capture_default_str();
                           app.add_option("--port", a->port, "TCP port on localhost (0: any free port)")
                               ->capture_default_str()
                               ->check(CLI::Range(0, 65535));
                           return [a] { return run_serve(*a); };
                         });
