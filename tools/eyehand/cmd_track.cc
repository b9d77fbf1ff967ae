// eyehand track: the head following the moving hand (stage-1 training motion), with
// stereo frames showing the detections, the error series as CSV and a plot.
#include "model/core/atomic_file.h"
#include "model/image_files/image_files.h"
#include "rig/load.h"
#include "rig/output_folder.h"
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"
#include "tools/eyehand/stop_on_signal.h"
#include "tools/protocols/progress.h"
#include "tools/protocols/tracking.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace eyehand::cli {
namespace {

namespace fs = std::filesystem;

struct TrackOptions {
  std::string rig = default_rig_path();
  std::string out;
  int ticks = 750;
  int every = 5;
  std::optional<std::uint64_t> seed;
  bool force = false;
};

std::string frame_name(long tick) {
  char name[32];
  std::snprintf(name, sizeof name, "%06ld.png", tick);
  return name;
}

int run_track(const TrackOptions& o) {
  if (o.ticks <= 0) throw std::invalid_argument("--ticks must be positive, got " + std::to_string(o.ticks));
  if (o.every <= 0) throw std::invalid_argument("--every must be positive, got " + std::to_string(o.every));
  protocols::TrackingConfig config;
  config.ticks = o.ticks;
  if (o.seed) config.seed = *o.seed;
  config.validate();

  const fs::path out(o.out);
  const rig::OutputFolder out_folder = rig::prepare_output_folder(out, o.force, "--out", {o.rig});
  const fs::path frames = out / "frames";
  fs::create_directories(frames);

  StoppableRig rig(open_moving_rig(o.rig, o.seed));  // Ctrl-C stops it
  rig->activate();
  protocols::HandEyeConfig hand_eye = protocols::experiment_hand_eye_config();
  hand_eye.regions_of_interest = false;  // the frames it writes are whole
  protocols::HandEyeLoop loop(*rig, hand_eye);

  long written = 0;
  auto save_frame = [&](const protocols::TrackingSample& sample, const protocols::TickView& view,
                        const rig::Observation& observation) {
    if (sample.tick % o.every != 0 || !observation.has_frame) return;
    const cv::Mat pair = protocols::stereo_overlay(observation.frame, view, loop.stereo_geometry());
    const fs::path file = frames / frame_name(sample.tick);
    write_png_atomic(file, pair);
    ++written;
  };
  protocols::ProgressBar bar("tracking", o.ticks);
  const protocols::TrackingRun run =
      protocols::run_tracking(loop, config, save_frame, [&bar](long done, long) { bar.update(done); });
  bar.finish();
  rig->deactivate();

  protocols::write_tracking_csv(run, out / "tracking.csv");
  protocols::save_tracking_plot(run, out / "tracking_error.png");

  const protocols::TrackingSummary& s = run.summary;
  std::printf("warm-up: %d ticks, hand %s\n", s.warmup_ticks, s.warmup_fixated ? "fixated" : "NOT fixated");
  std::printf("tracking: %ld ticks, hand lost in %ld (longest %ld in a row), %ld detections refused as no marker\n",
              s.ticks, s.lost_ticks, s.longest_lost_ticks, s.implausible);
  if (s.lost_ticks < s.ticks) std::printf("cyclopean error: RMS %.3f px, max %.3f px\n", s.rms_error_px, s.max_error_px);
  std::printf("wrote %ld frames to %s, %s, %s\n", written, frames.c_str(), (out / "tracking.csv").c_str(),
              (out / "tracking_error.png").c_str());
  if (!s.ever_fixated) {
    // Not a result: the outputs show what the cameras saw, the exit code says it failed.
    const rig::ExperimentRoles& roles = loop.roles().named;
    std::fprintf(stderr,
                 "track: the hand was never fixated: lost in %ld of %ld ticks (%.1f s), seen by both eyes in %ld; "
                 "%ld detections refused as no marker. Is the hand marker (link '%s', %s) in view of both cameras "
                 "from the gaze start? (experiments: in %s)\n",
                 s.lost_ticks, s.ticks, s.lost_ticks * rig->tick_seconds(), s.ticks - s.lost_ticks, s.implausible,
                 roles.marker_link.c_str(), rig::to_string(roles.marker_color), o.rig.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND(
    "track", "the head following the moving hand: stereo frames with detections, error CSV and plot",
    [](CLI::App& app) -> std::function<int()> {
      auto o = std::make_shared<TrackOptions>();
      app.add_option("--rig", o->rig, "rig description (YAML), URDF or recording folder")->capture_default_str();
      add_release_flag(app);
      app.add_option("--out", o->out, "output folder (frames/, tracking.csv, tracking_error.png)")->required();
      add_force_flag(app, o->force);
      app.add_option("--ticks", o->ticks, "ticks of the stage-1 motion to follow (25 per second)")
          ->capture_default_str()
          ->check(positive_count());
      app.add_option("--every", o->every, "write every K-th tick's stereo frame")->capture_default_str()->check(integer_in(1, kMaxEvery));
      app.add_option("--seed", o->seed, "replaces the rig's seed and seeds the motion")->check(seed_value());
      return [o] { return run_track(*o); };
    });

}  // namespace eyehand::cli
